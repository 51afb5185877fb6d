mapfkc_test(test_cli
  SOURCES test_bench_command.cpp test_usage.cpp test_generate_command.cpp test_golden_plan.cpp
    test_outputs.cpp test_import_command.cpp test_fast_start.cpp test_report_command.cpp
    test_execute_command.cpp
  LIBS mapfkc::format)
add_dependencies(test_cli mapfkc)
