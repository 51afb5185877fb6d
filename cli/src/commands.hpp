// The subcommands of the `mapfkc` binary. Each add_*_command registers one
// subcommand on the app; when it runs, its callback stores the exit code
// (0 success, 1 infeasible or unsolved, 2 bad input) in `exit_code`.
#pragma once

#include <CLI/CLI.hpp>

namespace mapfkc::cli {

void add_plan_command(CLI::App& app, int& exit_code);
void add_validate_command(CLI::App& app, int& exit_code);
void add_execute_command(CLI::App& app, int& exit_code);
void add_convert_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
void add_heatmap_command(CLI::App& app, int& exit_code);
void add_chart_command(CLI::App& app, int& exit_code);
void add_report_command(CLI::App& app, int& exit_code);
void add_generate_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_diff_command(CLI::App& app, int& exit_code);
void add_demo_command(CLI::App& app, int& exit_code);

}  // namespace mapfkc::cli
