# What the two loops share, one library per layer (docs/architecture.md draws them). Each links only the
# layers below it, so a call running the wrong way does not link; scripts/check_layers.py checks includes.
function(rastray_layer name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(rastray_${name} STATIC ${sources})
  target_include_directories(rastray_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(rastray_${name} PUBLIC rastray_flags glm::glm ${ARGN})
endfunction()

# util: errors, threads, memory, input files, warnings, all-or-nothing output sets, the line tokenizer.
rastray_layer(util Threads::Threads)
# geometry: the lecture's catalogue of intersection tests and the exact predicates (a leaf).
rastray_layer(geometry)
# image: 8-bit images, sRGB, PNG/PFM/EXR files, the font, panel composition, heatmaps, GIF.
rastray_layer(image rastray_util)
target_link_libraries(rastray_image PRIVATE tinyexr::tinyexr PkgConfig::STB)
# scene: the model, camera, shapes, textures, mesh diagnostics; scene/load: JSON, OBJ, texture files, and the
# checks and replies of the meshes Assimp reads in rastray-import (src/import/, which links Assimp).
rastray_layer(scene rastray_image rastray_geometry rastray_util nlohmann_json::nlohmann_json)
target_link_libraries(rastray_scene PRIVATE tinyobjloader::tinyobjloader PkgConfig::STB)
# shading: surfaces, primitive hits, Blinn-Phong, shadow rules, the triangles the rasterizers draw.
rastray_layer(shading rastray_scene)
# step: the loop cursor interface, its events and the overlays that draw a cursor.
rastray_layer(step rastray_shading)

# Everything above, for the code and tests that use the whole of common/.
add_library(rastray_common INTERFACE)
target_link_libraries(rastray_common INTERFACE rastray_step)

# The default scene is assets/scenes/default.json, compiled in so `rastray compare` runs anywhere.
file(READ ${CMAKE_SOURCE_DIR}/assets/scenes/default.json RASTRAY_DEFAULT_SCENE_JSON)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/scene/load/default_scene_json.h.in ${CMAKE_BINARY_DIR}/generated/rastray/default_scene_json.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/assets/scenes/default.json)
