# rastray_viewer: the classroom viewer -- a GLFW window, OpenGL 3.3 core through epoxy, Dear ImGui 1.86.
# Debian's libimgui-dev ships the library but only the *sources* of the GLFW and OpenGL 3 backends, so they
# are compiled into this target. Without them the viewer is switched off (build_features.h then says so).
find_path(IMGUI_BACKEND_DIR imgui_impl_glfw.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends /usr/share/imgui/backends
  NO_DEFAULT_PATH)
if(NOT IMGUI_BACKEND_DIR OR NOT EXISTS ${IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp)
  message(WARNING "rastray viewer: the ImGui GLFW/OpenGL3 backend sources were not found; building without the viewer")
  set(RASTRAY_VIEWER OFF PARENT_SCOPE)
  return()
endif()

# Every .cpp below src/viewer, the geometry playground's pages (playground/*_page.cpp) among them.
file(GLOB_RECURSE VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(IMGUI_BACKEND_SOURCES ${IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp ${IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp)
add_library(rastray_viewer STATIC ${VIEWER_SOURCES} ${IMGUI_BACKEND_SOURCES})

# One GL loader for the whole program: the OpenGL 3 backend uses epoxy too, instead of its own gl3w copy.
# (-w: third-party sources; their warnings are not ours.)
set_source_files_properties(${IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-include;epoxy/gl.h;-w")
set_source_files_properties(${IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp PROPERTIES COMPILE_OPTIONS "-w")
target_include_directories(rastray_viewer PRIVATE /usr/include/imgui/backends)
target_compile_definitions(rastray_viewer PRIVATE GLFW_INCLUDE_NONE)
target_link_libraries(rastray_viewer PUBLIC rastray_renderers PRIVATE glfw PkgConfig::IMGUI PkgConfig::EPOXY)

# The GLSL the viewer draws with, compiled in as raw strings: the display and heatmap shaders the GL
# reference also uses (shaders/display.*, shaders/heatmap.frag) and the viewer's own (shaders/viewer_*).
file(GLOB VIEWER_SHADER_FILES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/shaders/display.vert ${CMAKE_SOURCE_DIR}/shaders/display.frag
  ${CMAKE_SOURCE_DIR}/shaders/heatmap.frag
  ${CMAKE_SOURCE_DIR}/shaders/viewer_*.vert ${CMAKE_SOURCE_DIR}/shaders/viewer_*.frag)
set(VIEWER_SHADER_ENTRIES "")
foreach(shader_file ${VIEWER_SHADER_FILES})
  file(READ ${shader_file} shader_text)
  get_filename_component(shader_name ${shader_file} NAME)
  string(APPEND VIEWER_SHADER_ENTRIES "    {\"${shader_name}\", R\"viewer_glsl(${shader_text})viewer_glsl\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${shader_file})
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/gl/viewer_shaders.h.in ${CMAKE_BINARY_DIR}/generated/rastray/viewer_shaders.h @ONLY)
