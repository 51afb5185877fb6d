# A project outside mapfkc that uses it as a library, the way a planner's own
# tests would: find_package with one component, link, validate in-process.
# Built by the test `library_consumer` against a tree installed in the build
# folder (tests/consumer/run.cmake).
cmake_minimum_required(VERSION 3.22)
project(mapfkc_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mapfkc 0.3 REQUIRED COMPONENTS validator)

add_executable(validate_plan main.cpp)
target_link_libraries(validate_plan PRIVATE mapfkc::validator)

# The importers are a component of their own; asking for it a second time
# adds mapfkc::import (and what it needs) to what is already loaded.
find_package(mapfkc 0.3 REQUIRED COMPONENTS import)
add_executable(import_plan import_plan.cpp)
target_link_libraries(import_plan PRIVATE mapfkc::import mapfkc::validator)
