cmake_minimum_required(VERSION 3.20)
project(candela VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: the tests run Monte Carlo estimates and need the speed.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

# The binary lands at build/candela, as SPEC.md promises.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(PkgConfig REQUIRED)
find_package(embree 3 REQUIRED)
find_package(OpenEXR 3 REQUIRED CONFIG)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Catch2 2 REQUIRED)
# Debian's CMake package file for OpenColorIO is broken; pkg-config is not.
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
# OpenImageIO (image reading, MIP resizing; only in the dlopen'ed oiio_module/, see
# picture_io/oiio_module.h): Debian's CMake package file for it lists the programs of
# openimageio-tools as imported targets and fails without them; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# libpng writes the PNG pictures (picture_io/png_writer.cpp).
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
# Assimp (mesh files, scene_io/mesh_file.cpp only): Debian 12's CMake config names a draco::draco
# target it does not define; pkg-config works.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
# FreeType draws legend text (picture_io/picture_text.h says why not through OIIO 2.4's render_text).
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)

# Where the shipped data (OCIO config, example scenes, IES files) lives in a source checkout.
set(CANDELA_DATA_DIR "${CMAKE_SOURCE_DIR}/data")

include(CTest)
include(Catch)

add_subdirectory(spectral)
add_subdirectory(geometry)
add_subdirectory(materials)
add_subdirectory(transport)
add_subdirectory(oiio_module)
add_subdirectory(picture_io)
add_subdirectory(scene_io)
add_subdirectory(validation)
add_subdirectory(app)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
