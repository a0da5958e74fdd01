# One GoogleTest binary per module folder; every *_test.cpp below it is part of it.
include(GoogleTest)

function(rastray_test_binary name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/scenes.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  if(GMP_FOUND)
    target_link_libraries(${name} PRIVATE PkgConfig::GMP)
    target_compile_definitions(${name} PRIVATE RASTRAY_HAVE_GMP=1)
  endif()
  target_compile_definitions(${name} PRIVATE
    RASTRAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    RASTRAY_BINARY_DIR="${CMAKE_BINARY_DIR}"
    RASTRAY_CLI="$<TARGET_FILE:rastray>")
  # Tests that run the rastray command need it built; the unit tests of a library do not.
  if(NOT dir MATCHES "^(common|compare|raster|raytrace)$")
    add_dependencies(${name} rastray)
  endif()
  # Every texture, PNG and Assimp mesh is decoded in rastray-import (src/import/): the tests need it built.
  add_dependencies(${name} rastray-import)
  # The viewer's lesson tests shoot every lesson in four layouts once for the build (about 2 minutes on a quiet
  # 2-core machine, over 10 under a loaded one), and the second waits for the first's shots.
  set(timeout 600)
  if(dir STREQUAL "viewer")
    set(timeout 1800)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout})
endfunction()

rastray_test_binary(rastray_tests_common common rastray_common)
# The OBJ face tests hold the loader's triangulation to tinyobjloader's own.
target_link_libraries(rastray_tests_common PRIVATE tinyobjloader::tinyobjloader)
rastray_test_binary(rastray_tests_compare compare rastray_compare)
rastray_test_binary(rastray_tests_raster raster rastray_raster)
rastray_test_binary(rastray_tests_raytrace raytrace rastray_raytrace)
rastray_test_binary(rastray_tests_agreement agreement rastray_raster rastray_raytrace rastray_renderers)
rastray_test_binary(rastray_tests_cli cli rastray_renderers)
# The accuracy command's pure parts (the Pareto rule, the timing rounds), tested as units.
target_sources(rastray_tests_cli PRIVATE ${CMAKE_SOURCE_DIR}/src/cli/accuracy/pareto.cpp
                                         ${CMAKE_SOURCE_DIR}/src/cli/accuracy/timing.cpp)
target_include_directories(rastray_tests_cli PRIVATE ${CMAKE_SOURCE_DIR}/src)
rastray_test_binary(rastray_tests_step step rastray_renderers)
rastray_test_binary(rastray_tests_stress stress rastray_renderers)
rastray_test_binary(rastray_tests_badinput badinput rastray_renderers)
if(TARGET rastray_glref)
  rastray_test_binary(rastray_tests_glref glref rastray_renderers rastray_glref)
endif()
if(TARGET rastray_viewer)
  rastray_test_binary(rastray_tests_viewer viewer rastray_renderers rastray_viewer)
endif()

# The layer check (docs/architecture.md): every include points down the layers, and a wrong-way include is caught.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME Layers.IncludesPointDown COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/scripts/check_layers.py)
  add_test(NAME Layers.AWrongWayIncludeIsCaught COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/scripts/check_layers.py --self-test)
  # The importer sandbox under 200 mutations of Debian's test models (scripts/fuzz.sh mutate runs 10 000).
  add_test(NAME MeshMutation.Short COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/mutate_models.py
           --rastray $<TARGET_FILE:rastray> --count 200 --seed 29)
  set_tests_properties(MeshMutation.Short PROPERTIES TIMEOUT 300)
endif()

# Every lesson's handout (`rastray lesson NAME --out DIR`) opened in headless Chromium: every image loads
# (scripts/lesson_handouts.py; docs/lessons.md). Named Viewer... so that the ASan presets leave it out, as
# they leave out the viewer's screenshot tests: it renders every lesson step.
if(TARGET rastray_viewer)
  add_test(NAME ViewerLessons.EveryHandoutsImagesLoadInChromium
           COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/lesson_handouts.py --rastray $<TARGET_FILE:rastray>
                   --out ${CMAKE_BINARY_DIR}/test-handouts)
  set_tests_properties(ViewerLessons.EveryHandoutsImagesLoadInChromium PROPERTIES TIMEOUT 600)
endif()

# `rastray grade` on known-bug students and the starter kits (tests/grade/CMakeLists.txt).
add_subdirectory(grade)
