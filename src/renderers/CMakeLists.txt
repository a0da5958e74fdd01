# rastray_renderers: every renderer by name (the CLI, tests and viewer choose loops through it).
file(GLOB RENDERER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rastray_renderers STATIC ${RENDERER_SOURCES})
target_link_libraries(rastray_renderers PUBLIC rastray_raster rastray_raytrace rastray_compare)
if(TARGET rastray_glref)
  target_link_libraries(rastray_renderers PUBLIC rastray_glref)
endif()
