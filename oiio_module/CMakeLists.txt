# oiio_module/: every use of OpenImageIO, as a module that picture_io/oiio_module.cpp dlopens on
# first use (its header says why: linking OIIO costs every process 0.4 s of start-up). It
# includes picture_io's plain data headers and links nothing of Candela's.
add_library(candela_oiio MODULE oiio_entry.cpp oiio_read.cpp)
target_include_directories(candela_oiio PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(candela_oiio PRIVATE PkgConfig::OIIO)
# Beside build/candela, where the loader looks first.
set_target_properties(candela_oiio PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  OUTPUT_NAME candela_oiio
  CXX_VISIBILITY_PRESET hidden)
