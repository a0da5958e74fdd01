# libFuzzer targets for the inputs users hand to rastray (docs/robustness.md). clang only: configure
# with `cmake --preset fuzz`, which also instruments every library with -fsanitize=fuzzer-no-link,
# address and undefined behaviour. Short runs are ctests labelled fuzz-short; scripts/fuzz.sh runs long.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RASTRAY_FUZZ needs clang with libFuzzer: cmake --preset fuzz")
endif()

# stb_image and tinyobjloader compiled with the same instrumentation (see third_party_parsers.cpp).
add_library(rastray_fuzz_support OBJECT fuzz_support.cpp third_party_parsers.cpp)
target_link_libraries(rastray_fuzz_support PUBLIC rastray_common)
target_compile_options(rastray_fuzz_support PRIVATE -Wno-everything)  # third-party code: not ours to lint
# stb_image copies zero bytes to a null buffer for an empty IDAT chunk (stbi__getn, memcpy(NULL, p, 0)):
# undefined by the letter of the C standard, harmless with glibc, and not ours to fix. Only that
# check is off, and only for the third-party parsers; docs/robustness.md says so.
set_source_files_properties(third_party_parsers.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)

set(RASTRAY_FUZZ_SECONDS 20 CACHE STRING "How long each fuzz-short ctest fuzzes")
set(RASTRAY_FUZZ_TARGETS "")
# tinyexr too, for the EXR target only (it needs zlib).
find_package(ZLIB REQUIRED)
add_library(rastray_fuzz_exr OBJECT third_party_exr.cpp)
target_link_libraries(rastray_fuzz_exr PUBLIC ZLIB::ZLIB)
target_compile_options(rastray_fuzz_exr PRIVATE -Wno-everything)

function(rastray_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rastray_fuzz_support rastray_common ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # New inputs go to the build tree's corpus; the seeds in the source tree are only read.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  file(MAKE_DIRECTORY ${work} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  set(dict ${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
  set(dict_option "")
  if(EXISTS ${dict})
    set(dict_option -dict=${dict})
  endif()
  add_test(NAME ${name}_short
           COMMAND ${name} -max_total_time=${RASTRAY_FUZZ_SECONDS} -timeout=25 -rss_limit_mb=2560 -max_len=65536
                   -print_final_stats=1 ${dict_option} -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
                   ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(${name}_short PROPERTIES LABELS fuzz-short TIMEOUT 600)
  set(RASTRAY_FUZZ_TARGETS ${RASTRAY_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

rastray_fuzz_target(fuzz_obj)
rastray_fuzz_target(fuzz_scene_json)
rastray_fuzz_target(fuzz_pfm)
rastray_fuzz_target(fuzz_diff_png rastray_compare)
rastray_fuzz_target(fuzz_exr rastray_fuzz_exr)
rastray_fuzz_target(fuzz_scene_render rastray_renderers)
rastray_fuzz_target(fuzz_mesh_formats)
rastray_fuzz_target(fuzz_bvh_build rastray_raytrace)
# rastray's reading of rastray-import's replies, from arbitrary bytes (a broken or hostile child).
rastray_fuzz_target(fuzz_import_reply)
# Its seeds beyond the three small text files in the source tree: Debian's test models (assimp-testmodels),
# copied into the build tree's corpus at configure time rather than committed. Binary STL, binary and text
# PLY, OFF, .glb and a .gltf with its buffers and images in data: URIs; all under the 64 KiB -max_len.
set(assimp_models /usr/share/assimp/models)
if(EXISTS ${assimp_models})
  foreach(model STL/triangle.stl PLY/cube.ply PLY/cube_binary.ply PLY/cube_uv.ply PLY/float-color.ply OFF/Cube.off
                glTF2/BoxTextured-glTF-Binary/BoxTextured.glb glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf
                glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb)
    string(REPLACE "/" "_" seed ${model})
    configure_file(${assimp_models}/${model} ${CMAKE_CURRENT_BINARY_DIR}/corpus/fuzz_mesh_formats/debian_${seed} COPYONLY)
  endforeach()
endif()
# The targets that load meshes, textures or PNGs run rastray-import (src/import/), built with the same flags.
add_custom_target(fuzz_targets DEPENDS ${RASTRAY_FUZZ_TARGETS} rastray-import)
