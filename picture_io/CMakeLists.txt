# picture_io/: everything that writes, reads or converts pictures and results: spectral OpenEXR
# (the only OpenEXR user), OCIO pictures (the only OpenColorIO user), PNG writing through libpng,
# image reading and MIP resizing through OpenImageIO in the module it loads on first use
# (oiio_module.h, ../oiio_module/), legend text through FreeType (picture_text.cpp, its only user),
# false colour and lux maps, the pipeline check, sensor JSON, atomic file writes.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(candela_picture_io STATIC ${sources})
target_include_directories(candela_picture_io PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(candela_picture_io PUBLIC CANDELA_DATA_DIR="${CANDELA_DATA_DIR}")
target_link_libraries(candela_picture_io
  PUBLIC candela_transport candela_geometry candela_spectral nlohmann_json::nlohmann_json
  PRIVATE OpenEXR::OpenEXR PkgConfig::OCIO PkgConfig::PNG PkgConfig::FREETYPE)
target_compile_definitions(candela_picture_io PRIVATE
  CANDELA_OIIO_MODULE_PATH="$<TARGET_FILE:candela_oiio>")
# Whatever links picture_io may read images: the module is built first.
add_dependencies(candela_picture_io candela_oiio)
