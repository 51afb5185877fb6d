#include "commands.hpp"

#include <iostream>

namespace mapfkc::cli {

void add_chart_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("chart", "(not built yet)");
  cmd->callback([&exit_code] {
    std::cerr << "mapfkc chart: not built yet\n";
    exit_code = 2;
  });
}

}  // namespace mapfkc::cli
