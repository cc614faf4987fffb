# bench/: speed measurements (never asserted in tests). Built but not run by the test command.
file(GLOB bench_sources CONFIGURE_DEPENDS *.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE candela_app)
  target_compile_definitions(${name} PRIVATE CANDELA_DATA_DIR="${CANDELA_DATA_DIR}"
                                             CANDELA_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
