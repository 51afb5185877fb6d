cmake_minimum_required(VERSION 3.22)
project(mapfkc VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static libraries are linked into the drawing module (a shared object) too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MAPFKC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MAPFKC_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(MAPFKC_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(MAPFKC_TESTS "Build the tests" ON)
# OFF: everything but the drawing commands (render, heatmap, chart, report,
# demo, bench --plot), with no OpenCV or OSMesa at all.
option(MAPFKC_RENDER "Build the drawing module (needs OpenCV and OSMesa)" ON)

# Every dependency comes from Debian's packages; nothing is fetched.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)  # libMultiRobotPlanning's YAML (import/ only, private)
find_package(pugixml REQUIRED)   # Continuous-CBS and AA-SIPP-m XML (import/ only, private)
if(MAPFKC_RENDER)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()

if(MAPFKC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are the project's own business: PRIVATE on each target.
function(mapfkc_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion-null
    # GCC 12 reports false -Wrestrict positives on std::string concatenation (GCC PR 105651).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
endfunction()

# A part of the tree (ARCHITECTURE.md): the static library mapfkc_<name> of
# the sources given, known as mapfkc::<name>, whose public headers are under
# <name>/include/mapfkc/<name>/, built with the project's warnings.
function(mapfkc_part name)
  add_library(mapfkc_${name} STATIC ${ARGN})
  add_library(mapfkc::${name} ALIAS mapfkc_${name})
  target_include_directories(mapfkc_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  mapfkc_warnings(mapfkc_${name})
endfunction()

if(MAPFKC_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(MAPFKC_FUZZ)
  # The readers and the validator are fuzzed; everything they link is
  # instrumented. (The executor's property fuzzer needs the planner, which
  # clang 14 does not compile: tests/ replays it under g++.)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(base)
  add_subdirectory(format)
  add_subdirectory(import)
  add_subdirectory(validator)
  add_subdirectory(fuzz)
  return()
endif()

# An install() without COMPONENT (the binary and what it loads) is "runtime".
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)
add_subdirectory(base)
add_subdirectory(format)
add_subdirectory(import)
add_subdirectory(generate)
add_subdirectory(planner)
add_subdirectory(execute)
add_subdirectory(validator)
add_subdirectory(review)
add_subdirectory(bench)
if(MAPFKC_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(cli)
include(cmake/python.cmake)
if(MAPFKC_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/install.cmake)
include(cmake/packaging.cmake)

if(MAPFKC_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
