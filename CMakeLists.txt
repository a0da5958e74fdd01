cmake_minimum_required(VERSION 3.20)
project(rastray LANGUAGES CXX VERSION 0.1)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Optional parts, each on when its packages are found.
# The viewer needs a window system (GLFW, ImGui, epoxy); headless machines do without it.
option(RASTRAY_VIEWER "Build the GLFW + ImGui classroom viewer" ON)
# The GL reference draws through Mesa's OSMesa: a third, industrial opinion.
option(RASTRAY_GLREF "Build the OSMesa OpenGL reference renderer" ON)
# Embree is the peer the raycaster is benchmarked against.
option(RASTRAY_EMBREE "Benchmark against Embree" ON)
option(RASTRAY_TESTS "Build the GoogleTest suite" ON)
option(RASTRAY_BENCH "Build the Google Benchmark micro-benchmarks" ON)

find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(tinyexr REQUIRED)
# PLY, STL, OFF and glTF 2.0 meshes, read in the child process rastray-import (src/import/); OBJ keeps its own loader.
find_package(assimp CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Flags for the core, applied per target (see rastray_core_flags below).
# -ffp-contract=off: FMA contraction breaks exact arithmetic and watertight intersection (docs/conventions.md,
# "Floating point"; docs/stiff_cases.md, case 13).
add_library(rastray_flags INTERFACE)
target_compile_options(rastray_flags INTERFACE -ffp-contract=off -Wall -Wextra -Wno-unused-parameter)

add_subdirectory(src/common)
# rastray-import: the child process the mesh and image parsers run in (src/import/main.cpp).
add_subdirectory(src/import)
add_subdirectory(src/raster)
add_subdirectory(src/raytrace)
add_subdirectory(src/compare)

if(RASTRAY_GLREF)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  if(OSMESA_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/src/glref/CMakeLists.txt)
    add_subdirectory(src/glref)
  else()
    set(RASTRAY_GLREF OFF)
  endif()
endif()

add_subdirectory(src/renderers)

if(RASTRAY_VIEWER)
  find_package(glfw3 QUIET)
  pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
  pkg_check_modules(EPOXY IMPORTED_TARGET epoxy)
  if(glfw3_FOUND AND IMGUI_FOUND AND EPOXY_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/src/viewer/CMakeLists.txt)
    add_subdirectory(src/viewer)
  else()
    set(RASTRAY_VIEWER OFF)
  endif()
endif()

if(RASTRAY_EMBREE)
  find_package(embree 3 QUIET)
  if(NOT embree_FOUND)
    set(RASTRAY_EMBREE OFF)
  endif()
endif()

# The one place that says which optional parts were built.
foreach(part VIEWER GLREF EMBREE)
  if(RASTRAY_${part})
    set(RASTRAY_${part}_BOOL true)
  else()
    set(RASTRAY_${part}_BOOL false)
  endif()
endforeach()
configure_file(src/build_features.h.in ${CMAKE_BINARY_DIR}/generated/rastray/build_features.h)

add_subdirectory(src/cli)

# GMP (through Boost.Multiprecision) gives the tests and benchmarks an exact reference for the predicates.
pkg_check_modules(GMP IMPORTED_TARGET gmp)

if(RASTRAY_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(RASTRAY_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

message(STATUS "rastray: viewer=${RASTRAY_VIEWER} glref=${RASTRAY_GLREF} embree=${RASTRAY_EMBREE}")

# libFuzzer targets for the loaders and readers (clang only: cmake --preset fuzz; docs/robustness.md).
option(RASTRAY_FUZZ "Build the libFuzzer targets in tests/fuzz" OFF)
if(RASTRAY_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
