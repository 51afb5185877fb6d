#include "commands.hpp"

#include <iostream>

namespace mapfkc::cli {

void add_render_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("render", "(not built yet)");
  cmd->callback([&exit_code] {
    std::cerr << "mapfkc render: not built yet\n";
    exit_code = 2;
  });
}

}  // namespace mapfkc::cli
