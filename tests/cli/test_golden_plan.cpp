// End to end through the binary: the plan of the bundled sample instance is
// compared byte for byte with tests/golden/plan/, validated, and planning,
// validating and rendering twice give the same bytes.
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "run_command.hpp"
#include "test_support.hpp"

using mapfkc::test::run_mapfkc;
using mapfkc::test::ScratchDir;
using mapfkc::test::slurp;

namespace {

// The sample laid out as in samples/, so the plan's relative map path does
// not depend on where the source tree is.
void copy_sample(const ScratchDir& dir) {
  std::filesystem::create_directories(dir / "maps");
  std::filesystem::create_directories(dir / "instances");
  std::filesystem::copy_file(mapfkc::test::samples("maps/map1.map"), dir / "maps" / "map1.map");
  std::filesystem::copy_file(mapfkc::test::samples("instances/demo.json"),
                             dir / "instances" / "demo.json");
}

}  // namespace

TEST_CASE("golden: the plan of the demo instance, byte for byte, and feasible") {
  ScratchDir dir;
  copy_sample(dir);
  for (const std::string mode : {"--heuristic h2 --speed-step 0.5", "--fixed-speed 1"}) {
    CAPTURE(mode);
    const auto r =
        run_mapfkc("plan --instance instances/demo.json " + mode + " -o plan.json", dir.path());
    REQUIRE(r.exit_code == 0);
    const std::string name = mode.find("fixed") != std::string::npos ? "demo_fixed1.plan.json"
                                                                     : "demo_h2_step0.5.plan.json";
    mapfkc::test::check_golden_text("plan/" + name, slurp(dir / "plan.json"));
    const auto v = run_mapfkc("validate plan.json --report report.json", dir.path());
    CHECK(v.exit_code == 0);
    CHECK(mapfkc::read_report(dir / "report.json").valid);
  }
}

TEST_CASE("determinism: planning, validating and rendering twice give identical bytes") {
  ScratchDir dir;
  copy_sample(dir);
  for (int k = 0; k < 2; ++k) {
    const std::string n = std::to_string(k);
    REQUIRE(run_mapfkc("plan --instance instances/demo.json --heuristic h1 -o plan" + n + ".json",
                       dir.path())
                .exit_code == 0);
    REQUIRE(run_mapfkc("validate plan" + n + ".json --a-max 0.5 --report report" + n + ".json",
                       dir.path())
                .exit_code == 1);
    REQUIRE(
        run_mapfkc("render plan0.json --at 7.25 --size 320x180 -o frame" + n + ".png", dir.path())
            .exit_code == 0);
  }
  CHECK(slurp(dir / "plan0.json") == slurp(dir / "plan1.json"));
  CHECK(slurp(dir / "report0.json") == slurp(dir / "report1.json"));
  CHECK(slurp(dir / "frame0.png") == slurp(dir / "frame1.png"));
  // No timings inside the plan unless --stats is given.
  CHECK(slurp(dir / "plan0.json").find("runtime") == std::string::npos);
}
