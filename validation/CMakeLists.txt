# validation/: the one list of validation cases (closed forms, CIE tables, papers) that
# `candela validate` and tests/validation both run, and the report it writes.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(candela_validation STATIC ${sources})
target_include_directories(candela_validation PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(candela_validation PUBLIC candela_scene_io candela_picture_io candela_transport candela_spectral)
# GCC 12 reports a false -Wrestrict in std::string's operator+ inlined at -O2 (GCC bug 105329,
# fixed in GCC 13); nothing here overlaps.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(candela_validation PRIVATE -Wno-restrict)
endif()
