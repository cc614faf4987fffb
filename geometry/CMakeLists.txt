# geometry/: vectors, frames, transforms, shapes, meshes, shape sampling and the Embree scene
# (the only code that includes <embree3/rtcore.h>).
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(candela_geometry STATIC ${sources})
target_include_directories(candela_geometry PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(candela_geometry PUBLIC candela_spectral PRIVATE embree)
