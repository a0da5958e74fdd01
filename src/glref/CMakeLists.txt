# rastray_glref: the scene drawn by Mesa through OSMesa (offscreen, llvmpipe) with the GLSL in shaders/.
file(GLOB GLREF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rastray_glref STATIC ${GLREF_SOURCES})
target_link_libraries(rastray_glref PUBLIC rastray_common PRIVATE PkgConfig::OSMESA)
# The one switch renderers.cpp looks at to call into glref.
target_compile_definitions(rastray_glref PUBLIC RASTRAY_HAVE_GLREF=1)

# The shaders compiled in (so an installed rastray runs without the source tree): each file becomes a raw
# string in a generated header; editing or adding a shader re-runs CMake.
file(GLOB RASTRAY_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag)
set(RASTRAY_BUILTIN_SHADER_ENTRIES "")
foreach(shader_file ${RASTRAY_SHADER_FILES})
  file(READ ${shader_file} shader_text)
  get_filename_component(shader_name ${shader_file} NAME)
  string(APPEND RASTRAY_BUILTIN_SHADER_ENTRIES "    {\"${shader_name}\", R\"rastray_glsl(${shader_text})rastray_glsl\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${shader_file})
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/builtin_shaders.h.in ${CMAKE_BINARY_DIR}/generated/rastray/builtin_shaders.h @ONLY)
