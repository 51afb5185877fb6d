// Messages that say what to do: a file given where
// another kind belongs is named as what it is and sent where it goes, an
// unknown flag suggests the nearest, a number too large is out of range.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>

#include "run_command.hpp"
#include "test_support.hpp"

using mapfkc::test::check_refused;
using mapfkc::test::run_mapfkc;
using mapfkc::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

const std::string kMap = "type octile\nheight 1\nwidth 3\nmap\n...\n";
const std::string kLacam = "agents=1\nmap_file=line.map\nsolution=\n0:(0,0),\n1:(1,0),\n";

}  // namespace

TEST_CASE("messages: a lacam solution given as a plan names the format and the flag") {
  ScratchDir dir;
  mapfkc::test::write_file(dir / "line.map", kMap);
  mapfkc::test::write_file(dir / "sol.txt", kLacam);
  const auto r = run_mapfkc("validate sol.txt", dir.path());
  check_refused(r,
                "sol.txt: not a mapfkc plan; it looks like a lacam file: read it with "
                "--import lacam (or --import auto)");
  // And so read, its map_file= is the map (item 6).
  const auto imported = run_mapfkc("validate --import lacam sol.txt", dir.path());
  INFO(imported.err);
  CHECK(imported.exit_code == 0);
}

TEST_CASE("messages: a .map given as the plan, a .scen given as --map, say where they go") {
  ScratchDir dir;
  mapfkc::test::write_file(dir / "line.map", kMap);
  mapfkc::test::write_file(dir / "line-even-1.scen",
                           "version 1\n0\tline.map\t3\t1\t0\t0\t2\t0\t2\n");
  mapfkc::test::write_file(dir / "sol.txt", kLacam);
  check_refused(run_mapfkc("validate line.map", dir.path()),
                "line.map: a MovingAI map, not a plan: give it with --map FILE.map");
  check_refused(run_mapfkc("validate line-even-1.scen", dir.path()),
                "line-even-1.scen: a MovingAI scenario (.scen), not a plan: `mapfkc plan "
                "--instance FILE.scen` plans it");
  check_refused(run_mapfkc("validate --import lacam sol.txt --map line-even-1.scen", dir.path()),
                "line-even-1.scen: a MovingAI scenario (.scen), not a map: give the .map its "
                "lines name as --map, the .scen as --scen");
}

TEST_CASE("messages: an unknown flag suggests the nearest the command has") {
  ScratchDir dir;
  const auto r = run_mapfkc("validate p.json --vmax 2", dir.path());
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--vmax is not a flag of validate, did you mean --v-max?") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  const auto far = run_mapfkc("validate p.json --zzzzzzzz", dir.path());
  CHECK(far.exit_code == 2);
  CHECK(far.err.find("did you mean") == std::string::npos);
}

TEST_CASE("messages: executing a plan without a_max names the plan file") {
  ScratchDir dir;
  mapfkc::test::write_file(
      dir / "fixed.json",
      R"({"format": "mapfkc.plan", "version": 1, "map": {"width": 3, "height": 1, "rows": ["..."]},
          "model": {"radius": 0.4, "v_max": 1, "a_max": null, "d_max": null, "turn_time": 1},
          "agents": [{"id": 0, "goal": [2, 0], "states": [[0, 0, 0, 0, 1], [2, 2, 0, 0, 1]]}]})");
  check_refused(run_mapfkc("execute fixed.json -o out.json", dir.path()),
                "fixed.json: /model/a_max: the executing robot needs a finite positive "
                "acceleration (--a-max)",
                {dir / "out.json"});
}

TEST_CASE("messages: --fail-on , is refused itself, the next flag not taken as a class") {
  ScratchDir dir;
  const std::string plan =
      "'" + (fs::path(MAPFKC_TEST_DATA) / "validator" / "spec_example.json").string() + "'";
  const auto r = run_mapfkc("validate " + plan + " --fail-on , --summary", dir.path());
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        "mapfkc: error: --fail-on: the value ',' names nothing (give a value or leave "
        "the option out)\n");
  CHECK(run_mapfkc("validate " + plan + " --fail-on=,, --summary", dir.path())
            .err.find("--fail-on: the value ',,' names nothing") != std::string::npos);
  // Given twice, or comma-separated, both count.
  CHECK(run_mapfkc("validate " + plan + " --fail-on contact --fail-on limit --summary", dir.path())
            .exit_code == 0);
  CHECK(
      run_mapfkc("validate " + plan + " --fail-on contact,limit --summary", dir.path()).exit_code ==
      0);
}

TEST_CASE("messages: numeric flags read decimal text only, as the files' numbers are") {
  ScratchDir dir;
  mapfkc::test::write_file(dir / "line.map", kMap);
  mapfkc::test::write_file(dir / "line.scen", "version 1\n0\tline.map\t3\t1\t0\t0\t2\t0\t2\n");
  // A leading 0 is a decimal digit (CLI11 alone read 010 as octal 8).
  const auto planned =
      run_mapfkc("plan --instance line.scen -o p.json --order random --seed 010 --speed-step 0.25",
                 dir.path());
  REQUIRE(planned.exit_code == 0);
  const std::string plan = mapfkc::test::slurp(dir / "p.json");
  CHECK(mapfkc::test::has(plan, "\"seed\": 10}"));
  CHECK(mapfkc::test::has(plan, "\"speed_step\": 0.25"));
  // Hexadecimal, a '+', a decimal comma, a fraction for a count: refused
  // before any work, one line naming the flag and the text.
  const std::string plan_cmd = "plan --instance line.scen -o q.json ";
  const std::string bench_cmd = "bench --map line.map --agents 1 --csv b.csv ";
  const std::pair<std::string, std::string> cases[] = {
      {plan_cmd + "--speed-step 0x1p-1", "--speed-step: must be a decimal number, found '0x1p-1'"},
      {plan_cmd + "--fixed-speed +1", "--fixed-speed: must be a decimal number, found '+1'"},
      {plan_cmd + "--v-max 1,5", "--v-max: must be a positive number, found '1,5'"},
      {plan_cmd + "--suboptimality 0x2",
       "--suboptimality: must be a number from 1 to 100, found '0x2'"},
      {plan_cmd + "--seed 0x10", "--seed: must be a whole number from 0 to 2^64-1, found '0x10'"},
      {bench_cmd + "--agents 1,0x2", "--agents: must be a whole number, found '0x2'"},
      {bench_cmd + "--agents 99999999999", "--agents: out of range: must be from -2147483648"},
      {bench_cmd + "--instances 0x10",
       "--instances: must be a whole number from 1 to 10000, found '0x10'"},
      {bench_cmd + "--jobs 1.5", "--jobs: must be a whole number from 1 to 1024, found '1.5'"},
      {bench_cmd + "--speed-steps 0.5,1e400",
       "--speed-steps: must be a decimal number, found '1e400'"},
      {bench_cmd + "--execute-speeds 1,inf",
       "--execute-speeds: must be a decimal number, found 'inf'"},
      {"validate p.json --violations-per-type 0x1",
       "--violations-per-type: must be a whole number, found '0x1'"},
      {"validate p.json --import lacam --map line.map --scen-agents 010.0",
       "--scen-agents: must be a positive whole number, found '010.0'"},
  };
  for (const auto& [args, message] : cases) {
    CAPTURE(args);
    const auto r = run_mapfkc(args, dir.path());
    check_refused(r, "mapfkc: error: " + message, {dir / "q.json", dir / "b.csv"});
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("messages: render reads --follow and its times as decimal text") {
  ScratchDir dir;
  mapfkc::test::write_file(dir / "line.map", kMap);
  mapfkc::test::write_file(dir / "line.scen", "version 1\n0\tline.map\t3\t1\t0\t0\t2\t0\t2\n");
  REQUIRE(run_mapfkc("plan --instance line.scen -o p.json", dir.path()).exit_code == 0);
  // 010 is agent 10, not agent 8 (octal); the plan has agent 0 only.
  check_refused(run_mapfkc("render p.json --at 1 -o f.png --follow 010", dir.path()),
                "the plan has no agent 10", {dir / "f.png"});
  check_refused(run_mapfkc("render p.json --at 1 -o f.png --follow 0x10", dir.path()),
                "--follow: must be a whole number, found '0x10'", {dir / "f.png"});
  check_refused(run_mapfkc("render p.json --at 0x1 -o f.png", dir.path()),
                "--at: must be a decimal number, found '0x1'", {dir / "f.png"});
  check_refused(run_mapfkc("render p.json -o v.mp4 --from 0 --to 1e", dir.path()),
                "--to: must be a decimal number, found '1e'", {dir / "v.mp4"});
  REQUIRE(run_mapfkc("render p.json --at 1 -o f.png --follow 00", dir.path()).exit_code == 0);
}
