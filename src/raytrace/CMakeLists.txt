# rastray_raytrace: pixel→triangle loops (naive and fast), BVH, shadow rays.
file(GLOB_RECURSE RAYTRACE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rastray_raytrace STATIC ${RAYTRACE_SOURCES})
target_link_libraries(rastray_raytrace PUBLIC rastray_common)
