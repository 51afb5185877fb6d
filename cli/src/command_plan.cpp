#include "commands.hpp"

#include <iostream>

namespace mapfkc::cli {

void add_plan_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("plan", "(not built yet)");
  cmd->callback([&exit_code] {
    std::cerr << "mapfkc plan: not built yet\n";
    exit_code = 2;
  });
}

}  // namespace mapfkc::cli
