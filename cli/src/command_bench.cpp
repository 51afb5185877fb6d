#include "commands.hpp"

#include <iostream>

namespace mapfkc::cli {

void add_bench_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("bench", "(not built yet)");
  cmd->callback([&exit_code] {
    std::cerr << "mapfkc bench: not built yet\n";
    exit_code = 2;
  });
}

}  // namespace mapfkc::cli
