# scene_io/: reading scenes into the in-memory Scene: Candela JSON (with lines), the spectra,
# materials and amounts it names, IES LM-63 files, mesh files (Assimp, mesh_file.cpp only),
# image textures and pbrt-v4 scene files (converted to Candela JSON). It uses picture_io for
# atomic writes and image reading, never the other way round.
file(GLOB_RECURSE pbrt_csv CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/data/pbrt/*.csv")
set(embedded "${CMAKE_CURRENT_BINARY_DIR}/pbrt_spectra_embedded.cpp")
add_custom_command(
  OUTPUT "${embedded}"
  COMMAND ${CMAKE_COMMAND} -DIN_DIR=${CMAKE_SOURCE_DIR}/data/pbrt -DOUT=${embedded}
          -DFUNC=pbrtSpectraTables -DHEADER=scene_io/pbrt_spectra_embedded.h
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_csv.cmake
  DEPENDS ${pbrt_csv} ${CMAKE_SOURCE_DIR}/cmake/embed_csv.cmake
  COMMENT "Embedding pbrt-v4 named spectra")
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(candela_scene_io STATIC ${sources} "${embedded}")
target_include_directories(candela_scene_io PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(candela_scene_io
  PUBLIC candela_picture_io candela_transport candela_geometry candela_spectral
         nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::ASSIMP)
# The texture lookup's sigmoids vectorise only without errno semantics for sqrt (its argument
# is >= 1, so errno could never be set).
set_source_files_properties(image_texture.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
