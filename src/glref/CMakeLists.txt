# rastray_glref: the scene drawn by Mesa through OSMesa (offscreen, llvmpipe) with the GLSL in shaders/.
file(GLOB GLREF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rastray_glref STATIC ${GLREF_SOURCES})
# OSMesa is opened at run time (osmesa_library.h), not linked: only its headers, and the library's path.
target_link_libraries(rastray_glref PUBLIC rastray_common PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(rastray_glref PRIVATE ${OSMESA_INCLUDE_DIRS})
find_library(RASTRAY_OSMESA_PATH NAMES ${OSMESA_LIBRARIES} HINTS ${OSMESA_LIBRARY_DIRS})
if(NOT RASTRAY_OSMESA_PATH)
  set(RASTRAY_OSMESA_PATH "libOSMesa.so")
endif()
target_compile_definitions(rastray_glref PRIVATE RASTRAY_OSMESA_LIBRARY="${RASTRAY_OSMESA_PATH}")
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
