# rastray_compare: two frames side by side -- the per-pixel diff and the mismatch classes.
file(GLOB COMPARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rastray_compare STATIC ${COMPARE_SOURCES})
target_link_libraries(rastray_compare PUBLIC rastray_common)
