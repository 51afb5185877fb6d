// The `mapfkc` command line: one binary, one subcommand per job. Errors in
// input become one line on stderr and exit code 2 (formats.md, "Exit codes").
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "commands.hpp"
#include "draw_module.hpp"
#include "mapfkc/format/file_io.hpp"
#include "mapfkc/format/input_error.hpp"
#include "mapfkc/format/message_text.hpp"

#ifndef MAPFKC_VERSION
#define MAPFKC_VERSION "unknown"
#endif

namespace {

// An empty argument is never a valid value ("-o ''" would mean stdout, "--map ''"
// no map): refused before any work, naming the flag before it.
std::optional<std::string> empty_argument(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const std::size_t equals = arg.find('=');
    if (arg.rfind("--", 0) == 0 && equals != std::string::npos && equals + 1 == arg.size())
      return arg.substr(0, equals) + ": the value is empty";
    if (arg.empty()) {
      if (i > 1 && argv[i - 1][0] == '-') return std::string(argv[i - 1]) + ": the value is empty";
      return "argument " + std::to_string(i) + " is empty";
    }
  }
  return std::nullopt;
}

// Lost output is an error too (a full disk, `> /dev/full`): one line, exit 2.
int check_stdout(int exit_code) {
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  if (flushed && std::cout.good() && std::ferror(stdout) == 0) return exit_code;
  std::cerr << "mapfkc: error: cannot write to standard output"
            << (error != 0 ? std::string(" (") + std::strerror(error) + ")" : std::string())
            << "\n";
  return 2;
}

// The regular files among the arguments, for a message that must name them.
std::string file_arguments(int argc, char** argv) {
  std::string files;
  for (int i = 2; i < argc; ++i) {
    std::error_code ec;
    if (argv[i][0] == '-' || !std::filesystem::is_regular_file(argv[i], ec)) continue;
    files += (files.empty() ? " on " : ", ") + mapfkc::quoted_for_message(argv[i]);
  }
  return files;
}

int run(int argc, char** argv) {
  CLI::App app{
      "mapfkc: multi-agent path finding with kinematic constraints.\n"
      "Plans that respect speed and acceleration limits, an independent\n"
      "continuous-time validator, and replay videos and velocity charts.",
      "mapfkc"};
  app.set_version_flag("--version", std::string("mapfkc ") + MAPFKC_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  if (const auto empty = empty_argument(argc, argv)) {
    std::cerr << "mapfkc: error: " << *empty << " (give a value or leave the option out)\n";
    return 2;
  }
  // No command may overwrite a file it read (`validate p.json --report p.json`).
  mapfkc::refuse_outputs_onto_inputs();
  mapfkc::remove_outputs_on_signal();

  int exit_code = 0;
  mapfkc::cli::add_plan_command(app, exit_code);
  mapfkc::cli::add_validate_command(app, exit_code);
  mapfkc::cli::add_execute_command(app, exit_code);
  mapfkc::cli::add_convert_command(app, exit_code);
  mapfkc::cli::add_generate_command(app, exit_code);
  mapfkc::cli::add_bench_command(app, exit_code);
  mapfkc::cli::add_report_command(app, exit_code);
  // The drawing commands (render, heatmap, chart, demo) come from the drawing module,
  // loaded only when one of them runs; otherwise --help lists their summaries.
  if (mapfkc::cli::runs_drawing_command(argc, argv)) {
    try {
      mapfkc::cli::load_drawing_commands(app, exit_code);
    } catch (const mapfkc::cli::DrawModuleError& e) {
      std::cerr << "mapfkc: error: " << argv[1] << ": " << e.what() << "\n";
      return 3;
    }
  } else {
    mapfkc::cli::add_drawing_command_summaries(app);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other input error; the usage is one --help away.
    std::cerr << "mapfkc: error: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const mapfkc::InputError& e) {
    std::cerr << "mapfkc: error: " << e.what() << "\n";
    return 2;
  } catch (const mapfkc::cli::DrawModuleError& e) {
    std::cerr << "mapfkc: error: " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr << "mapfkc: error: out of memory in '" << (argc > 1 ? argv[1] : "mapfkc") << "'"
              << file_arguments(argc, argv) << " (the input is too large for this machine)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mapfkc: internal error: " << e.what() << "\n";
    return 3;
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) { return check_stdout(run(argc, argv)); }
