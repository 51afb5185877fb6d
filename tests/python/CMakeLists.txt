# The Python module's tests (pytest), run against the build tree's package
# (build/python) with the interpreter it was built for; each compares with
# what the `mapfkc` binary gives for the same input. Skipped, with the
# reason, where pytest or numpy is missing (exit 77).
if(NOT MAPFKC_PYTHON)
  return()
endif()
add_test(NAME python.pytest
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py
          -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS python
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MAPFKC_BINARY=$<TARGET_FILE:mapfkc>;MAPFKC_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;MAPFKC_SAMPLES=${PROJECT_SOURCE_DIR}/samples;PYTHONDONTWRITEBYTECODE=1")

# The package as `cmake --install` lays it out, imported from the prefix.
add_test(NAME python.installed COMMAND ${CMAKE_COMMAND}
  -D BUILD_DIR=${PROJECT_BINARY_DIR}
  -D PREFIX=${PROJECT_BINARY_DIR}/python-prefix
  -D SITE=${MAPFKC_PYTHON_INSTALL_DIR}
  -D PYTHON=${Python3_EXECUTABLE}
  -D FEASIBLE=${PROJECT_SOURCE_DIR}/tests/data/validator/spec_example.json
  -D INFEASIBLE=${PROJECT_SOURCE_DIR}/tests/data/validator/golden_plan.json
  -P ${CMAKE_CURRENT_SOURCE_DIR}/installed.cmake)
set_tests_properties(python.installed PROPERTIES LABELS python)
