mapfkc_test(test_cli
  SOURCES test_bench_command.cpp test_usage.cpp test_generate_command.cpp test_golden_plan.cpp
    test_outputs.cpp test_import_command.cpp test_fast_start.cpp test_report_command.cpp
    test_execute_command.cpp test_ci_outputs.cpp test_messages.cpp test_diff_command.cpp
    test_plan_command.cpp test_validate_command.cpp
  LIBS mapfkc::format mapfkc::validator
  # The cases that run a drawing command (left out without MAPFKC_RENDER).
  DRAWING_CASES
    "the shards of the grid, concatenated in order, are the whole grid"
    "--merge reads the executor's rows (mode execute) as it reads fixed ones, and plots them"
    "fast start: without the drawing module, validate works and render says why, exit 3"
    "determinism: planning, validating and rendering twice give identical bytes"
    "an output that is one of the command's inputs is refused and the input kept"
    "empty values, seeds past 2^64, too many agents and one file for two outputs are refused"
    "demo reads a .scen as a scenario"
    "mapfkc report writes the review folder of an infeasible plan and exits 1"
    "mapfkc report writes the same bytes for the same input"
    "mapfkc report shows a given report, and its limits, instead of judging again"
    "mapfkc report refuses bad input with one line, exit 2 and no page"
    "mapfkc report --import judges a classical plan against the given limits"
    "mapfkc report refuses the report of another plan, naming both files"
    "mapfkc report refuses the report of a plan with another model or map"
    "mapfkc report shows a report without a digest, saying it was not checked"
    "mapfkc report checks its options before writing anything"
    "mapfkc report replaces a review folder whole or not at all"
    "mapfkc report never replaces a folder that is not a review"
    "mapfkc report --import with a file name that is not UTF-8 writes a whole page"
    "every subcommand explains itself with --help"
    "bad flag values exit 2 with one line naming the flag and the value, before any work"
    "fast start: --version, --help and validate load no drawing library, render does"
    "cli import: convert, render and chart take the same flags, model flags are recorded"
    "mapfkc report --video off writes no video, the count said is the count found"
    "mapfkc report stopped by SIGTERM leaves no hidden folder and the old page as it was"
    "hardening 17.2: plan, bench and demo refuse too many speed levels with exit 2"
    "messages: render reads --follow and its times as decimal text")
add_dependencies(test_cli mapfkc)
# The JUnit schema check of test_ci_outputs.cpp: xmllint from Debian's
# libxml2-utils (`make deps` installs it); without it those tests fail saying so.
find_program(MAPFKC_XMLLINT_PROGRAM xmllint)
if(NOT MAPFKC_XMLLINT_PROGRAM)
  set(MAPFKC_XMLLINT_PROGRAM "")
endif()
target_compile_definitions(test_cli PRIVATE MAPFKC_XMLLINT="${MAPFKC_XMLLINT_PROGRAM}")
# Whether the drawing module is built: `report` writes its page either way.
target_compile_definitions(test_cli PRIVATE MAPFKC_DRAWING=$<BOOL:${MAPFKC_RENDER}>)

# The drawing commands, whose pictures are read back with OpenCV: built only
# with the drawing module.
if(MAPFKC_RENDER)
  mapfkc_test(test_cli_drawing
    SOURCES test_render_command.cpp test_heatmap_command.cpp
    LIBS mapfkc::format ${OpenCV_LIBS})
  target_include_directories(test_cli_drawing SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  add_dependencies(test_cli_drawing mapfkc)
endif()
