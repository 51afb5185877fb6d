// The fast start: commands that do not draw never load the drawing module
// (nor OpenCV and OSMesa behind it), validate works where it cannot be
// loaded, `render` then says so in one line, and validate takes many plans.
#include <algorithm>
#include <filesystem>
#include <string>

#include "run_command.hpp"
#include "test_support.hpp"

using mapfkc::test::check_refused;
using mapfkc::test::run_mapfkc;
using mapfkc::test::run_raw;
using mapfkc::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

std::string validator_fixture(const std::string& name) {
  return "'" + (fs::path(MAPFKC_TEST_DATA) / "validator" / name).string() + "'";
}

bool loads_render_libraries(const std::string& ld_debug_output) {
  return ld_debug_output.find("libopencv") != std::string::npos ||
         ld_debug_output.find("libOSMesa") != std::string::npos ||
         ld_debug_output.find("mapfkc-draw") != std::string::npos;
}

}  // namespace

TEST_CASE("fast start: --version, --help and validate load no drawing library, render does") {
  ScratchDir dir;
  for (const std::string& args :
       {std::string("--version"), std::string("--help"), std::string("validate --help"),
        "validate " + validator_fixture("spec_example.json")}) {
    CAPTURE(args);
    const auto r = run_raw("LD_DEBUG=libs", MAPFKC_BINARY, args, dir.path());
    CHECK(r.exit_code == 0);
    CHECK_FALSE(loads_render_libraries(r.err));
  }
  const auto render = run_raw("LD_DEBUG=libs", MAPFKC_BINARY, "render --help", dir.path());
  CHECK(render.exit_code == 0);
  CHECK(loads_render_libraries(render.err));
}

TEST_CASE("fast start: without the drawing module, validate works and render says why, exit 3") {
  ScratchDir dir;
  // A copy of the binary alone in a folder: its module is nowhere to be found.
  const fs::path lone = dir / "mapfkc";
  fs::copy_file(MAPFKC_BINARY, lone);
  const auto valid =
      run_raw("", lone, "validate " + validator_fixture("spec_example.json"), dir.path());
  CHECK(valid.exit_code == 0);
  CHECK(valid.out.find("feasible: 1 agent") == 0);
  const auto help = run_raw("", lone, "--help", dir.path());
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("\n  render ") != std::string::npos);
  const std::string bench_plot = "bench --map '" +
                                 (fs::path(MAPFKC_SAMPLES) / "maps" / "map1.map").string() +
                                 "' --agents 2 --plot b.png";
  for (const std::string& args :
       {std::string("render p.json -o r.mp4"), std::string("chart p.json -o c.png"),
        std::string("demo"), bench_plot}) {
    CAPTURE(args);
    const auto r = run_raw("", lone, args, dir.path());
    CHECK(r.exit_code == 3);
    CHECK(r.err.find("the drawing module mapfkc-draw.so is not installed") != std::string::npos);
    CHECK(r.err.find('\n') == r.err.size() - 1);
  }
  CHECK_FALSE(fs::exists(dir / "b.png"));  // refused before the benchmark ran
  // A module that is there but cannot be loaded (here: not a shared object).
  mapfkc::test::write_file(dir / "mapfkc-draw.so", "not an ELF file");
  const auto broken = run_raw("", lone, "render p.json -o r.mp4", dir.path());
  CHECK(broken.exit_code == 3);
  CHECK(broken.err.find("mapfkc: error: render: cannot load the drawing module: ") == 0);
  CHECK(broken.err.find('\n') == broken.err.size() - 1);
  CHECK(run_raw("", lone, "validate " + validator_fixture("spec_example.json"), dir.path())
            .exit_code == 0);
}

TEST_CASE("fast start: validate takes several plans, one verdict line each") {
  ScratchDir dir;
  mapfkc::test::write_file(dir / "broken.json", "{\"format\": \"mapfkc.plan\", ");
  const std::string good = validator_fixture("spec_example.json");
  const std::string bad = validator_fixture("golden_plan.json");
  const auto both = run_mapfkc("validate " + good + " " + bad, dir.path());
  CHECK(both.exit_code == 1);
  CHECK(both.out.find("spec_example.json: feasible: 1 agent") != std::string::npos);
  CHECK(both.out.find("golden_plan.json: infeasible: ") != std::string::npos);
  CHECK(std::count(both.out.begin(), both.out.end(), '\n') == 3);  // and the summary
  const auto malformed = run_mapfkc("validate " + good + " broken.json " + bad, dir.path());
  CHECK(malformed.exit_code == 2);
  CHECK(std::count(malformed.out.begin(), malformed.out.end(), '\n') == 3);
  CHECK(malformed.out.ends_with("; 1 could not be read: broken.json\n"));
  CHECK(malformed.err.find("mapfkc: error: broken.json: line 1") == 0);
  const auto feasible = run_mapfkc("validate " + good + " " + good, dir.path());
  CHECK(feasible.exit_code == 0);
  for (const char* flag : {"--report r.json", "--format json"}) {
    CAPTURE(flag);
    const auto r = run_mapfkc("validate " + good + " " + good + " " + flag, dir.path());
    check_refused(r, "takes one plan, found 2", {dir / "r.json"});
  }
}

TEST_CASE("fast start: a big plan is validated in bounded memory, an ignored field not stored") {
  // Hardening item 13: memory was ~270 bytes per state and 26 per byte of an
  // ignored field, because the whole JSON tree was built first. Here 10^6
  // states (about 30 MB of text) and 20 MB of `{}` in an ignored field must
  // pass with 256 MB of address space.
  ScratchDir dir;
  {
    std::string text = R"({"format": "mapfkc.plan", "version": 1,
 "map": {"width": 4, "height": 2000, "rows": [)";
    for (int y = 0; y < 2000; ++y) text += y == 0 ? "\"....\"" : ",\"....\"";
    text +=
        R"(]}, "model": {"radius": 0.4, "v_max": 1, "a_max": null, "d_max": null, "turn_time": 0},
 "ignored": [{})";
    for (int i = 0; i < 7000000; ++i) text += ",{}";
    text += R"(], "agents": [)";
    for (int a = 0; a < 1000; ++a) {
      text += (a == 0 ? "" : ",") + std::string(R"({"id": )") + std::to_string(a) +
              R"(, "goal": [0, )" + std::to_string(a * 2) + R"(], "states": [)";
      for (int k = 0; k < 1000; ++k) {
        text +=
            (k == 0 ? "[" : ",[") + std::to_string(k) + ", 0, " + std::to_string(a * 2) + ", 0, 0]";
      }
      text += "]}";
    }
    text += "]}\n";
    mapfkc::test::write_file(dir / "big.json", text);
  }
  const auto r = run_raw(mapfkc::test::address_space_limit(262144), MAPFKC_BINARY,
                         "validate big.json", dir.path());
  CHECK(r.err == "");
  CHECK(r.exit_code == 0);
  CHECK(r.out == "feasible: 1000 agents, 1000000 states, 0 violations\n");
}
