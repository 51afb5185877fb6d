# doctest_discover_tests makes each case a ctest test named after it, and
# CMake splits names at ';' into lists: a case with ';' in its name becomes
# two ctest names that match no case and "pass" without running. Refuse them.
file(GLOB_RECURSE sources "${DIR}/*.cpp")
set(bad "")
foreach(source IN LISTS sources)
  file(STRINGS "${source}" lines REGEX "TEST_CASE\\(\"[^\"]*\\;")
  foreach(line IN LISTS lines)
    string(APPEND bad "\n  ${source}: ${line}")
  endforeach()
endforeach()
if(bad)
  message(FATAL_ERROR "test case names with ';' never run under ctest:${bad}")
endif()
