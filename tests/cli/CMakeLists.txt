mapfkc_test(test_cli
  SOURCES test_bench_command.cpp test_usage.cpp test_generate_command.cpp test_golden_plan.cpp
    test_outputs.cpp test_import_command.cpp test_fast_start.cpp test_report_command.cpp
    test_execute_command.cpp test_ci_outputs.cpp
  LIBS mapfkc::format)
add_dependencies(test_cli mapfkc)
# The JUnit schema check of test_ci_outputs.cpp: xmllint from Debian's
# libxml2-utils (`make deps` installs it); without it those tests fail saying so.
find_program(MAPFKC_XMLLINT_PROGRAM xmllint)
if(NOT MAPFKC_XMLLINT_PROGRAM)
  set(MAPFKC_XMLLINT_PROGRAM "")
endif()
target_compile_definitions(test_cli PRIVATE MAPFKC_XMLLINT="${MAPFKC_XMLLINT_PROGRAM}")
