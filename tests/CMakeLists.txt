find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

# One test executable per component; fixtures are found through
# MAPFKC_TEST_DATA and MAPFKC_SAMPLES, never through the working directory.
function(mapfkc_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${PROJECT_SOURCE_DIR}/tests/test_main.cpp ${T_SOURCES})
  target_link_libraries(${name} PRIVATE doctest::doctest ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    MAPFKC_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    MAPFKC_SAMPLES="${PROJECT_SOURCE_DIR}/samples"
    MAPFKC_GOLDEN="${PROJECT_SOURCE_DIR}/tests/golden"
    MAPFKC_BINARY="$<TARGET_FILE:mapfkc>")
  mapfkc_warnings(${name})
  doctest_discover_tests(${name} ADD_LABELS 1)
endfunction()

foreach(component format import generate planner execute validator render cli browser)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()

# The installed package, used from outside: tests/consumer built against a
# tree installed into the build folder, with this build's compiler and flags
# (a sanitizer build's libraries need the sanitizer at link time too).
set(consumer_flags "${CMAKE_CXX_FLAGS}")
if(MAPFKC_SANITIZE)
  string(APPEND consumer_flags " -fsanitize=address,undefined")
endif()
add_test(NAME library_consumer COMMAND ${CMAKE_COMMAND}
  -D BUILD_DIR=${PROJECT_BINARY_DIR}
  -D PREFIX=${PROJECT_BINARY_DIR}/consumer-prefix
  -D SOURCE_DIR=${PROJECT_SOURCE_DIR}/tests/consumer
  -D CONSUMER_DIR=${PROJECT_BINARY_DIR}/consumer-build
  -D BUILD_TYPE=${CMAKE_BUILD_TYPE}
  -D CXX=${CMAKE_CXX_COMPILER}
  "-D CXX_FLAGS=${consumer_flags}"
  -D FEASIBLE=${PROJECT_SOURCE_DIR}/tests/data/validator/spec_example.json
  -D INFEASIBLE=${PROJECT_SOURCE_DIR}/tests/data/validator/golden_plan.json
  -D IMPORT_PATHS=${PROJECT_SOURCE_DIR}/tests/data/import/eecbs/paths.txt
  -D IMPORT_MAP=${PROJECT_SOURCE_DIR}/tests/data/import/import_grid.map
  -P ${PROJECT_SOURCE_DIR}/tests/consumer/run.cmake)
