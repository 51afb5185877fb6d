// Runs the mapfkc binary from tests and captures its exit code and output.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mapfkc::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `mapfkc ARGS` (ARGS is shell syntax) in `dir`, with no display.
inline CommandResult run_mapfkc(const std::string& args, const std::filesystem::path& dir) {
  const std::filesystem::path out = dir / ".stdout";
  const std::filesystem::path err = dir / ".stderr";
  const std::string command = "cd '" + dir.string() + "' && env -u DISPLAY '" +
                              std::string(MAPFKC_BINARY) + "' " + args + " >'" + out.string() +
                              "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace mapfkc::test
