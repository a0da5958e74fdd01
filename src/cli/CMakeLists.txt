# rastray_renderers: every renderer by name (the CLI, tests and viewer choose loops through it).
file(GLOB RENDERER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/renderers/*.cpp)
add_library(rastray_renderers STATIC ${RENDERER_SOURCES})
target_link_libraries(rastray_renderers PUBLIC rastray_raster rastray_raytrace)
if(TARGET rastray_glref)
  target_link_libraries(rastray_renderers PUBLIC rastray_glref)
endif()

# The rastray command.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rastray ${CLI_SOURCES})
target_link_libraries(rastray PRIVATE rastray_renderers CLI11::CLI11)
if(TARGET rastray_viewer)
  target_link_libraries(rastray PRIVATE rastray_viewer)
endif()
