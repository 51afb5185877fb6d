#include "run_command.hpp"
#include "test_support.hpp"

using mapfkc::test::run_mapfkc;
using mapfkc::test::ScratchDir;

TEST_CASE("--help lists every subcommand with one line each, and exits 0") {
  ScratchDir dir;
  const auto r = run_mapfkc("--help", dir.path());
  CHECK(r.exit_code == 0);
  for (const char* name : {"plan", "validate", "render", "chart", "generate", "bench", "demo"}) {
    CAPTURE(name);
    CHECK(r.out.find(std::string("\n  ") + name + " ") != std::string::npos);
  }
}

TEST_CASE("--version prints the version") {
  ScratchDir dir;
  const auto r = run_mapfkc("--version", dir.path());
  CHECK(r.exit_code == 0);
  CHECK(r.out.rfind("mapfkc ", 0) == 0);
}

TEST_CASE("every subcommand explains itself with --help") {
  ScratchDir dir;
  for (const char* name : {"plan", "validate", "convert", "render", "chart", "generate",
                           "generate map", "generate instance", "bench", "demo"}) {
    CAPTURE(name);
    const auto r = run_mapfkc(std::string(name) + " --help", dir.path());
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("Usage:") != std::string::npos);
  }
}

TEST_CASE("usage errors exit 2 with a message") {
  ScratchDir dir;
  for (const char* args : {"", "frobnicate", "generate", "generate map --bogus",
                           "generate instance --agents x", "generate map --preset map9 -o m.map"}) {
    CAPTURE(args);
    const auto r = run_mapfkc(args, dir.path());
    CHECK(r.exit_code == 2);
    CHECK_FALSE(r.err.empty());
  }
}
