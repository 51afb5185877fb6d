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

/// Runs `PREFIX BINARY ARGS` through the shell in `dir`: PREFIX and ARGS
/// are shell syntax (PREFIX such as "LD_DEBUG=libs" or "ulimit -v N &&").
inline CommandResult run_raw(const std::string& prefix, const std::filesystem::path& binary,
                             const std::string& args, const std::filesystem::path& dir) {
  const std::filesystem::path out = dir / ".stdout";
  const std::filesystem::path err = dir / ".stderr";
  const std::string command = "cd '" + dir.string() + "' && " + prefix + " '" + binary.string() +
                              "' " + args + " >'" + out.string() + "' 2>'" + err.string() +
                              "' </dev/null";
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// The run_raw prefix that limits the command's address space to `kib`
/// KiB ("ulimit -v KIB &&"); empty under AddressSanitizer, which reserves
/// terabytes of shadow address space, so that no such limit can apply
/// there (the Release and Debug runs check it).
inline std::string address_space_limit(long kib) {
#if defined(__SANITIZE_ADDRESS__)
  (void)kib;
  return "";
#else
  return "ulimit -v " + std::to_string(kib) + " &&";
#endif
}

/// Runs `mapfkc ARGS` (ARGS is shell syntax) in `dir`, with no display.
inline CommandResult run_mapfkc(const std::string& args, const std::filesystem::path& dir) {
  return run_raw("env -u DISPLAY", MAPFKC_BINARY, args, dir);
}

}  // namespace mapfkc::test
