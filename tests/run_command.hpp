// Runs the mapfkc binary from tests and captures its exit code and output,
// and checks a command's refusal of bad input.
#pragma once

#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <source_location>
#include <sstream>
#include <string>

#include "test_support.hpp"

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

/// Checks that `r` is a refusal of bad input: exit code 2, stderr containing
/// `message` (the offending thing), and none of `not_written` on disk. The
/// failing CHECK's line is this function's, so a failure also names the
/// caller's line (`where`), what was printed, and the file that exists.
inline void check_refused(const CommandResult& r, const std::string& message,
                          std::initializer_list<std::filesystem::path> not_written = {},
                          const std::source_location where = std::source_location::current()) {
  INFO("refusal checked at " << std::string(where.file_name()) << ":" << where.line());
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK_MESSAGE(has(r.err, message), "stderr does not contain: " << message);
  for (const std::filesystem::path& path : not_written) {
    CHECK_MESSAGE(!std::filesystem::exists(path), "written though refused: " << path.string());
  }
}

}  // namespace mapfkc::test
