// `--import KIND|auto` on validate, convert, render and chart, run as a user
// would: each format judged under its own assumptions and on a real robot,
// malformed files refused with exit 2, and `generate instance --format scen`.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "mapfkc/format/instance.hpp"
#include "mapfkc/format/movingai.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "run_command.hpp"
#include "test_support.hpp"

using mapfkc::test::check_refused;
using mapfkc::test::has;
using mapfkc::test::run_mapfkc;
using mapfkc::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

std::string data(const std::string& name) {
  return "'" + (fs::path(MAPFKC_TEST_DATA) / "import" / name).string() + "'";
}

const std::string kMap = " --map " + data("lorr.map");

}  // namespace

TEST_CASE("cli import: LoRR plans of all generations are feasible under the start-kit's model") {
  ScratchDir dir;
  for (const char* file :
       {"lorr_2023.json", "lorr_2024.json", "lorr_2026.json", "lorr_mapf.json"}) {
    INFO(file);
    const auto r = run_mapfkc("validate --import lorr " + data(file) + kMap, dir.path());
    CHECK(r.exit_code == 0);
    CHECK(has(r.out, "feasible: "));
  }
  const auto a = run_mapfkc("validate --import auto " + data("lorr_2026.json") + kMap, dir.path());
  CHECK(a.exit_code == 0);
  CHECK(has(a.err, "--import auto: reading"));
  CHECK(has(a.err, "as lorr"));
}

TEST_CASE("cli import: on a real robot the same LoRR plan collides at the corner and jumps speed") {
  ScratchDir dir;
  const auto r = run_mapfkc("validate --import lorr " + data("lorr_2023.json") + kMap +
                                " --radius 0.5 --a-max 1 --d-max 1 --report r.json",
                            dir.path());
  CHECK(r.exit_code == 1);
  const mapfkc::Report report = mapfkc::read_report(dir / "r.json");
  CHECK(report.overridden == std::vector<std::string>{"radius", "a_max", "d_max"});
  int collisions = 0, accelerations = 0;
  for (const mapfkc::Violation& v : report.violations) {
    if (v.type == mapfkc::ViolationType::collision) ++collisions;
    if (v.type == mapfkc::ViolationType::acceleration) ++accelerations;
  }
  CHECK(collisions == 1);  // agent 0 follows agent 1 around the corner, 0.71 m apart
  CHECK(accelerations == 3);
  CHECK(has(r.out, "infinite acceleration"));
}

TEST_CASE("cli import: hand-made colliding plans are reported, tracker and lacam too") {
  ScratchDir dir;
  const auto lorr =
      run_mapfkc("validate --import lorr " + data("lorr_collide.json") + kMap, dir.path());
  CHECK(lorr.exit_code == 1);
  CHECK(has(lorr.out, "collision agents 0,1"));
  const std::string scen = " --scen " + data("lorr-even-1.scen");
  const auto ok =
      run_mapfkc("validate --import tracker " + data("tracker.csv") + kMap + scen, dir.path());
  CHECK(ok.exit_code == 0);
  const auto bad =
      run_mapfkc("validate --import auto " + data("tracker_collide.txt") + kMap + scen, dir.path());
  CHECK(bad.exit_code == 1);
  CHECK(has(bad.out, "collision agents 0,1"));
  const auto oriented =
      run_mapfkc("validate --import lacam " + data("lacam_oriented.txt") + kMap, dir.path());
  CHECK(oriented.exit_code == 0);
  const auto slow =
      run_mapfkc("validate --import lacam " + data("lacam_oriented.txt") + kMap + " --turn-time 2",
                 dir.path());
  CHECK(slow.exit_code == 1);
  CHECK(has(slow.out, "turn_rate"));
}

TEST_CASE("cli import: convert, render and chart take the same flags, model flags are recorded") {
  ScratchDir dir;
  auto r = run_mapfkc(
      "convert --import lorr " + data("lorr_2026.json") + kMap + " --dt 0.5 --a-max 2 -o p.json",
      dir.path());
  REQUIRE(r.exit_code == 0);
  const mapfkc::Plan plan = mapfkc::read_plan(dir / "p.json");
  CHECK(plan.model.v_max == 2.0);
  CHECK(plan.model.a_max == 2.0);
  CHECK(plan.planner["overridden"] == mapfkc::Json::array({"a_max"}));
  r = run_mapfkc(
      "render --import lorr " + data("lorr_2023.json") + kMap + " --at 0.5 --size 160x128 -o f.png",
      dir.path());
  CHECK(r.exit_code == 0);
  CHECK(fs::file_size(dir / "f.png") > 0);
  r = run_mapfkc("chart --import tracker " + data("tracker.txt") + kMap + " --scen " +
                     data("lorr-even-1.scen") + " --size 320x240 -o c.png",
                 dir.path());
  CHECK(r.exit_code == 0);
  CHECK(fs::exists(dir / "c.png"));
}

TEST_CASE("cli import: malformed files and misplaced flags exit 2 with the place named") {
  ScratchDir dir;
  mapfkc::test::write_file(dir / "bad.json",
                           "{\"actionModel\":\"MAPF_T\",\"teamSize\":1,\"start\":[[2,0,\"E\"]],"
                           "\"actualPaths\":[\"F,Q\"]}");
  mapfkc::test::write_file(dir / "bad.txt", "rd\nrx\n");
  struct Case {
    std::string args, message;
  };
  const std::string scen = " --scen " + data("lorr-even-1.scen");
  for (const Case& c : std::vector<Case>{
           {"validate --import lorr bad.json" + kMap, "bad.json: /actualPaths/0: character 3"},
           {"validate --import tracker bad.txt" + kMap + scen, "bad.txt: line 2, column 2"},
           {"validate --import tracker bad.txt" + kMap, "needs --scen"},
           {"validate --import lorr bad.json", "needs --map"},
           {"validate --import lacam " + data("lacam_oriented.txt") + kMap +
                " --lorr-paths planner",
            "--lorr-paths: only for --import lorr"},
           {"validate --import lorr " + data("lorr_2023.json") + kMap + scen,
            "--scen: only for --import tracker"},
           {"validate " + data("lorr_2023.json") + " --scen-agents 2", "--scen-agents"},
           {"validate --import auto " + data("lorr.map") + kMap, "recognises none"},
           {"convert --import lacam " + data("lacam_oriented.txt") + kMap +
                " --dt 5e-324 -o p.json",
            "between 1e-06 and 1e+06"},
           {"convert --import lacam " + data("lacam_oriented.txt") + kMap + " --dt 1e308 -o p.json",
            "between 1e-06 and 1e+06"}}) {
    INFO(c.args);
    const auto r = run_mapfkc(c.args, dir.path());
    check_refused(r, c.message);
  }
  CHECK_FALSE(fs::exists(dir / "p.json"));
}

TEST_CASE("cli import: generate instance --format scen writes MovingAI's tab-separated scenario") {
  ScratchDir dir;
  const std::string map = (fs::path(MAPFKC_SAMPLES) / "maps" / "map1.map").string();
  auto r =
      run_mapfkc("generate instance --map '" + map + "' --agents 4 --seed 3 -o i.json", dir.path());
  REQUIRE(r.exit_code == 0);
  r = run_mapfkc(
      "generate instance --map '" + map + "' --agents 4 --seed 3 --format scen -o i.scen",
      dir.path());
  REQUIRE(r.exit_code == 0);
  const std::string text = mapfkc::test::slurp(dir / "i.scen");
  CHECK(text.rfind("version 1\n", 0) == 0);
  CHECK(has(text, "\tmap1.map\t46\t24\t"));
  const auto entries = mapfkc::read_scen(dir / "i.scen");
  const mapfkc::Instance instance = mapfkc::read_instance(dir / "i.json");
  REQUIRE(entries.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(entries[i].start == instance.agents[i].start);
    CHECK(entries[i].goal == instance.agents[i].goal);
    CHECK(entries[i].optimal_length >= std::abs(entries[i].start.x - entries[i].goal.x));
    CHECK(entries[i].bucket == static_cast<int>(entries[i].optimal_length / 4));
  }
}

TEST_CASE("cli import: --dt on an XML log is refused, the log times every section") {
  ScratchDir dir;
  const auto r =
      run_mapfkc("validate --import ccbs " + data("ccbs/log.xml") + " --dt 2", dir.path());
  check_refused(r, "--dt: only for the grid formats");
  const auto a =
      run_mapfkc("validate --import auto " + data("aasipp/log.xml") + " --dt 2", dir.path());
  check_refused(a, "--dt: only for the grid formats");
}

TEST_CASE("cli import: the auto line escapes the file name as error messages do") {
  ScratchDir dir;
  const std::string name = "p\x1b[31m.json";
  fs::copy_file(fs::path(MAPFKC_TEST_DATA) / "import" / "lorr_2026.json", dir / name);
  const auto r = run_mapfkc("validate --import auto '" + name + "'" + kMap, dir.path());
  CHECK(r.exit_code == 0);
  CHECK(has(r.err, "reading p\\x1b[31m.json as lorr"));
  CHECK_FALSE(has(r.err, "\x1b"));
}

TEST_CASE("cli import: a plan beyond a plan's bounds is refused and nothing is written") {
  ScratchDir dir;
  // 1100 moves at --dt 1e6 end after 1.1e9 s, past the 1e9 a plan may hold.
  mapfkc::test::write_file(dir / "long.txt", "550r550l\n");
  mapfkc::test::write_file(
      dir / "line.map", "type octile\nheight 1\nwidth 600\nmap\n" + std::string(600, '.') + "\n");
  mapfkc::test::write_file(dir / "line-even-1.scen",
                           "version 1\n0\tline.map\t600\t1\t0\t0\t0\t0\t0\n");
  const auto r = run_mapfkc(
      "convert --import tracker long.txt --map line.map --scen line-even-1.scen --dt 1e6 -o p.json",
      dir.path());
  check_refused(r, "beyond a plan's limit", {dir / "p.json"});
  const auto ok = run_mapfkc(
      "convert --import tracker long.txt --map line.map --scen line-even-1.scen --dt 1e5 -o p.json",
      dir.path());
  CHECK(ok.exit_code == 0);
  CHECK(run_mapfkc("validate p.json", dir.path()).exit_code == 0);
}

TEST_CASE("cli generate: a .scen for a map named with a space reads back, a tab is refused") {
  ScratchDir dir;
  mapfkc::test::write_file(
      dir / "my map.map",
      "type octile\nheight 4\nwidth 8\nmap\n........\n........\n........\n........\n");
  const auto r = run_mapfkc(
      "generate instance --map 'my map.map' --agents 2 --seed 1 --format scen -o 'my map-1.scen'",
      dir.path());
  REQUIRE(r.exit_code == 0);
  const std::vector<mapfkc::ScenEntry> entries = mapfkc::read_scen(dir / "my map-1.scen");
  REQUIRE(entries.size() == 2);
  CHECK(entries[0].map_name == "my map.map");
  fs::copy_file(dir / "my map.map", dir / "tab\tmap.map");
  const auto t = run_mapfkc(
      "generate instance --map 'tab\tmap.map' --agents 2 --seed 1 --format scen -o t.scen",
      dir.path());
  check_refused(t, "must not be empty or hold a tab", {dir / "t.scen"});
}
