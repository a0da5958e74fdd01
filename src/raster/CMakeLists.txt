# rastray_raster: triangle→pixel loops (naive and fast), clipping, fill rule, shadow map.
file(GLOB_RECURSE RASTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rastray_raster STATIC ${RASTER_SOURCES})
target_link_libraries(rastray_raster PUBLIC rastray_common)
