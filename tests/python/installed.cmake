# The test `python.installed`: install the "python" component into PREFIX
# and import the package from there alone (PYTHONPATH = the prefix's
# site-packages folder), judging a feasible and an infeasible plan. Run with
# cmake -P and -D BUILD_DIR, PREFIX, SITE (relative to PREFIX), PYTHON,
# FEASIBLE, INFEASIBLE.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --component python
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install --component python failed (${rc}):\n${out}${err}")
endif()
set(script [=[
import sys, mapfkc
assert mapfkc.__file__.startswith(sys.argv[1]), mapfkc.__file__
print(mapfkc.validate(mapfkc.read_plan(sys.argv[2])).valid, mapfkc.validate(mapfkc.read_plan(sys.argv[3])).valid)
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/${SITE}
  ${PYTHON} -c "${script}" ${PREFIX}/${SITE} ${FEASIBLE} ${INFEASIBLE}
  WORKING_DIRECTORY ${PREFIX} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "True False\n")
  message(FATAL_ERROR "import mapfkc from ${PREFIX}/${SITE}: exit ${rc}, output:\n${out}${err}")
endif()
message(STATUS "import mapfkc from ${PREFIX}/${SITE}: ${out}")
