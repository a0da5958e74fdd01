# rastray_common: the scene model, loaders, camera, shading, images, diff, geometry.
file(GLOB_RECURSE COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rastray_common STATIC ${COMMON_SOURCES})
target_include_directories(rastray_common PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(rastray_common
  PUBLIC glm::glm nlohmann_json::nlohmann_json rastray_flags Threads::Threads
  PRIVATE tinyobjloader::tinyobjloader tinyexr::tinyexr PkgConfig::STB)
# GMP/MPFR back the exact predicates' test references and fallbacks when present.
pkg_check_modules(GMP IMPORTED_TARGET gmp)
if(GMP_FOUND)
  target_link_libraries(rastray_common PUBLIC PkgConfig::GMP)
  target_compile_definitions(rastray_common PUBLIC RASTRAY_HAVE_GMP=1)
endif()

# The default scene is assets/scenes/default.json, compiled in so `rastray compare` runs anywhere.
file(READ ${CMAKE_SOURCE_DIR}/assets/scenes/default.json RASTRAY_DEFAULT_SCENE_JSON)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/default_scene_json.h.in ${CMAKE_BINARY_DIR}/generated/rastray/default_scene_json.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/assets/scenes/default.json)
