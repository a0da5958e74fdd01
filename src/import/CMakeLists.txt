# rastray-import: the child process that runs Assimp and stb_image for rastray (src/import/main.cpp,
# common/util/sandboxed_child.h). Placed beside the rastray binary, where rastray looks for it; the test
# binaries (build/tests) find it through the build-tree path compiled into rastray_util.
file(GLOB IMPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rastray-import ${IMPORT_SOURCES})
target_link_libraries(rastray-import PRIVATE rastray_scene assimp::assimp PkgConfig::STB)
set_target_properties(rastray-import PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/src/cli)
target_compile_definitions(rastray_util PRIVATE RASTRAY_IMPORTER_BUILD_PATH="$<TARGET_FILE:rastray-import>")
