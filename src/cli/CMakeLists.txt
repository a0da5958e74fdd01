# rastray_peers: the industrial peers `rastray bench` times ours against. Embree is linked only when CMake
# found it (RASTRAY_EMBREE); otherwise a stub says it is unavailable.
if(RASTRAY_EMBREE)
  add_library(rastray_peers STATIC ${CMAKE_CURRENT_SOURCE_DIR}/peers/embree_peer.cpp)
  target_link_libraries(rastray_peers PUBLIC rastray_common PRIVATE embree)
else()
  add_library(rastray_peers STATIC ${CMAKE_CURRENT_SOURCE_DIR}/peers/embree_none.cpp)
  target_link_libraries(rastray_peers PUBLIC rastray_common)
endif()

# The rastray command (bench/ holds the `rastray bench` suite: timing, rays, report, scaling;
# accuracy/ the `rastray accuracy` variants, metrics and plots).
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/accuracy/*.cpp)
add_executable(rastray ${CLI_SOURCES})
target_link_libraries(rastray PRIVATE rastray_renderers rastray_peers CLI11::CLI11)
# The child process rastray runs the mesh and image parsers in, built beside it (src/import/).
add_dependencies(rastray rastray-import)
if(TARGET rastray_viewer)
  target_link_libraries(rastray PRIVATE rastray_viewer)
endif()
