# One Catch2 test binary per library, registered with catch_discover_tests. Tests tagged [slow]
# are excluded by default (see .ci/run and README): CTest runs them with CANDELA_SLOW=1.
add_library(candela_catch_main OBJECT catch_main.cpp)
target_link_libraries(candela_catch_main PUBLIC Catch2::Catch2)

# Test-only helpers (writing odd EXR fixtures needs OpenEXR directly; the product keeps OpenEXR
# inside picture_io/spectral_exr).
add_library(candela_test_support STATIC support/exr_test_writer.cpp)
target_include_directories(candela_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(candela_test_support PUBLIC candela_picture_io PRIVATE OpenEXR::OpenEXR)

set(CANDELA_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
foreach(lib spectral geometry materials transport picture_io scene_io validation app)
  file(GLOB test_sources CONFIGURE_DEPENDS ${lib}/*.cpp)
  # catch_discover_tests splits test names at ';' (CMake's list separator), and the halves match
  # no test: such a test case would never run while ctest reports it passed. Refuse them.
  foreach(src ${test_sources})
    file(STRINGS ${src} semicolon_names REGEX "TEST_CASE\\(\"[^\"]*[;]")
    if(semicolon_names)
      message(FATAL_ERROR "${src}: a TEST_CASE name holds ';', which ctest cannot run: ${semicolon_names}")
    endif()
  endforeach()
  if(test_sources)
    add_executable(test_${lib} ${test_sources} $<TARGET_OBJECTS:candela_catch_main>)
    target_link_libraries(test_${lib} PRIVATE candela_${lib} Catch2::Catch2)
    if(lib MATCHES "_io$" OR lib STREQUAL "app")
      target_link_libraries(test_${lib} PRIVATE candela_test_support)
    endif()
    # Closed forms written once, in validation/closed_forms.h, for the validation list and the
    # transport and scene tests alike.
    if(lib STREQUAL "transport" OR lib STREQUAL "scene_io")
      target_link_libraries(test_${lib} PRIVATE candela_validation)
    endif()
    target_compile_definitions(test_${lib} PRIVATE
      CANDELA_TEST_DATA_DIR="${CANDELA_TEST_DATA_DIR}"
      CANDELA_BINARY="$<TARGET_FILE:candela>"
      CANDELA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    if(lib STREQUAL "app" OR lib STREQUAL "validation")
      add_dependencies(test_${lib} candela)
    endif()
    set_target_properties(test_${lib} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    # "~[slow]" keeps long tests out of the default run; CANDELA_SLOW=ON adds them.
    if(CANDELA_SLOW)
      catch_discover_tests(test_${lib} TEST_PREFIX "${lib}: ")
    else()
      catch_discover_tests(test_${lib} TEST_SPEC "~[slow]" TEST_PREFIX "${lib}: ")
    endif()
  endif()
endforeach()
