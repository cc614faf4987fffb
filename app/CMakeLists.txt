# app/: the `candela` command. Parses arguments, calls the libraries, maps errors to exit codes.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(candela_app STATIC ${sources})
target_include_directories(candela_app PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(candela_app PUBLIC candela_validation candela_scene_io candela_picture_io candela_transport candela_geometry candela_spectral CLI11::CLI11)
add_executable(candela main.cpp)
target_link_libraries(candela PRIVATE candela_app)
