# spectral/: wavelengths, spectra, CIE observers and illuminants, colorimetry, photometry, CRI.
# No third-party dependencies.
file(GLOB cie_csv CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/data/cie/*.csv")
set(embedded "${CMAKE_CURRENT_BINARY_DIR}/cie_tables_embedded.cpp")
add_custom_command(
  OUTPUT "${embedded}"
  COMMAND ${CMAKE_COMMAND} -DIN_DIR=${CMAKE_SOURCE_DIR}/data/cie -DOUT=${embedded}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_csv.cmake
  DEPENDS ${cie_csv} ${CMAKE_SOURCE_DIR}/cmake/embed_csv.cmake
  COMMENT "Embedding CIE tables")
# The ColorChecker reflectances of data/colorchecker/ (spectral/colorchecker.h), likewise.
file(GLOB colorchecker_csv CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/data/colorchecker/*.csv")
set(embedded_colorchecker "${CMAKE_CURRENT_BINARY_DIR}/colorchecker_tables_embedded.cpp")
add_custom_command(
  OUTPUT "${embedded_colorchecker}"
  COMMAND ${CMAKE_COMMAND} -DIN_DIR=${CMAKE_SOURCE_DIR}/data/colorchecker
          -DOUT=${embedded_colorchecker} -DFUNC=colorCheckerTables
          -DHEADER=spectral/colorchecker_tables_embedded.h
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_csv.cmake
  DEPENDS ${colorchecker_csv} ${CMAKE_SOURCE_DIR}/cmake/embed_csv.cmake
  COMMENT "Embedding ColorChecker tables")

file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(candela_spectral STATIC ${sources} "${embedded}" "${embedded_colorchecker}")
target_include_directories(candela_spectral PUBLIC ${CMAKE_SOURCE_DIR})
# The sigmoid fit's inner loop (rgb_to_spectrum.cpp, evaluate()) takes a square root per sample;
# without errno (never read here) GCC does them two at a time (sqrtpd) instead of one by one.
set_source_files_properties(rgb_to_spectrum.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
