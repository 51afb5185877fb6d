# The test `library_consumer`: install the build tree into PREFIX, build
# tests/consumer against it, and check its verdicts on a feasible and an
# infeasible plan. Run with cmake -P and -D BUILD_DIR, PREFIX, SOURCE_DIR,
# CONSUMER_DIR, BUILD_TYPE, CXX, CXX_FLAGS, FEASIBLE, INFEASIBLE, IMPORT_PATHS,
# IMPORT_MAP.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${CONSUMER_DIR})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --component development)
# Only what a library user needs is installed: the planner's search stays inside.
if(NOT EXISTS ${PREFIX}/include/mapfkc/planner/planner.hpp OR EXISTS ${PREFIX}/include/mapfkc/planner/sipp.hpp)
  message(FATAL_ERROR "the planner's installed headers should be planner.hpp alone")
endif()
if(NOT EXISTS ${PREFIX}/include/mapfkc/format/plan.hpp OR EXISTS ${PREFIX}/include/mapfkc/format/disk_fit.hpp)
  message(FATAL_ERROR "format's installed headers should leave out disk_fit.hpp")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${CONSUMER_DIR} -DCMAKE_PREFIX_PATH=${PREFIX}
  -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
run(${CMAKE_COMMAND} --build ${CONSUMER_DIR})

function(expect plan code text)
  execute_process(COMMAND ${CONSUMER_DIR}/validate_plan ${plan}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL code OR NOT out MATCHES "${text}")
    message(FATAL_ERROR "validate_plan ${plan}: exit ${rc} (expected ${code}), output:\n${out}${err}")
  endif()
  message(STATUS "validate_plan ${plan}: ${out}")
endfunction()
expect(${FEASIBLE} 0 "^feasible: ")
expect(${INFEASIBLE} 1 "^infeasible: [1-9][0-9]* violations, first ")

execute_process(COMMAND ${CONSUMER_DIR}/import_plan ${IMPORT_PATHS} ${IMPORT_MAP}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^feasible: 3 agents")
  message(FATAL_ERROR "import_plan ${IMPORT_PATHS}: exit ${rc} (expected 0), output:\n${out}${err}")
endif()
message(STATUS "import_plan ${IMPORT_PATHS}: ${out}")
