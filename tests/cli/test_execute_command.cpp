// `mapfkc execute` run as a user would: a fixed-speed plan driven by a real
// robot validates with no flags, an imported rotation is a deadlock (exit 1,
// nothing written unless --partial), bad input is exit 2 with one line.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "mapfkc/format/plan.hpp"
#include "run_command.hpp"
#include "test_support.hpp"

using mapfkc::test::check_refused;
using mapfkc::test::has;
using mapfkc::test::run_mapfkc;
using mapfkc::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

std::string data(const std::string& name) {
  return "'" + (fs::path(MAPFKC_TEST_DATA) / "execute" / name).string() + "'";
}

const std::string kRobot = " --radius 0.5 --v-max 2 --a-max 1 --d-max 1 --turn-time 1";
const std::string kOpen = " --map " + data("open4.map");

}  // namespace

TEST_CASE("cli execute: plan --fixed-speed, execute, validate with no flags") {
  ScratchDir dir;
  REQUIRE(run_mapfkc("generate map --preset map1 -o m.map", dir.path()).exit_code == 0);
  REQUIRE(run_mapfkc("generate instance --map m.map --agents 25 --seed 4 -o i.json", dir.path())
              .exit_code == 0);
  REQUIRE(run_mapfkc("plan --instance i.json --fixed-speed 2 -o fs.json", dir.path()).exit_code ==
          0);
  // The fixed-speed plan's a_max and d_max are null: the robot needs them.
  auto r = run_mapfkc("execute fs.json -o out.json", dir.path());
  check_refused(r, "--a-max", {dir / "out.json"});
  r = run_mapfkc("execute fs.json --a-max 1 --d-max 1 -o out.json", dir.path());
  REQUIRE(r.exit_code == 0);
  CHECK(has(r.out, "executed 25/25 agents: sum of costs "));
  r = run_mapfkc("validate out.json", dir.path());
  CHECK(r.exit_code == 0);
  CHECK(has(r.out, "feasible: 25 agents"));
  const mapfkc::Plan out = mapfkc::read_plan(dir / "out.json");
  CHECK(out.model.a_max == 1.0);
  CHECK(out.model.v_max == 2.0);
  // Delays, the same bytes for the same seed; --stats json.
  r = run_mapfkc(
      "execute fs.json --a-max 1 --d-max 1 --delay 0.3,2 --seed 9 -o d1.json"
      " --stats json",
      dir.path());
  REQUIRE(r.exit_code == 0);
  CHECK(has(r.out, "\"random_holds\": "));
  CHECK(has(r.out, "\"complete\": true"));
  REQUIRE(run_mapfkc("execute fs.json --a-max 1 --d-max 1 --delay 0.3,2 --seed 9 -o d2.json",
                     dir.path())
              .exit_code == 0);
  CHECK(mapfkc::test::slurp(dir / "d1.json") == mapfkc::test::slurp(dir / "d2.json"));
  CHECK(run_mapfkc("validate d1.json", dir.path()).exit_code == 0);
  // A robot from a file, the plan to stdout.
  mapfkc::test::write_file(dir / "robot.json",
                           R"({"radius": 0.4, "v_max": 1.5, "a_max": 0.5, "d_max": 0.5,)"
                           R"( "turn_time": 2})");
  r = run_mapfkc("execute fs.json --model robot.json", dir.path());
  REQUIRE(r.exit_code == 0);
  CHECK(has(r.out, "\"mapfkc.plan\""));
  CHECK(has(r.err, "executed 25/25 agents"));
}

TEST_CASE("cli execute: a lacam rotation is a deadlock, --partial writes what ran") {
  ScratchDir dir;
  auto r =
      run_mapfkc("execute --import lacam " + data("rotation.txt") + kOpen + kRobot + " -o out.json",
                 dir.path());
  CHECK(r.exit_code == 1);
  CHECK(has(r.out,
            "deadlock: agents 0, 1, 2, 3 at cells (1, 1), (2, 1), (1, 2), (2, 2), "
            "source time 0.000 s"));
  CHECK(has(r.err, "nothing written"));
  CHECK_FALSE(fs::exists(dir / "out.json"));
  r = run_mapfkc(
      "execute --import lacam " + data("rotation.txt") + kOpen + kRobot + " -o out.json --partial",
      dir.path());
  CHECK(r.exit_code == 1);
  CHECK(has(r.err, "wrote the executed part"));
  r = run_mapfkc("validate out.json", dir.path());
  CHECK(r.exit_code == 1);
  CHECK(has(r.out, "4 violations"));
  r = run_mapfkc("execute --import lacam " + data("swap.txt") + kOpen + kRobot + " -o s.json",
                 dir.path());
  CHECK(r.exit_code == 1);
  CHECK(has(r.out, "deadlock: agents 0, 1 at cells (0, 0), (1, 0)"));
  CHECK(has(r.err, "nothing written (--repair brings them home"));
  r = run_mapfkc("execute --import lacam " + data("follow.txt") + kOpen + kRobot + " -o f.json",
                 dir.path());
  CHECK(r.exit_code == 0);
  CHECK(run_mapfkc("validate f.json", dir.path()).exit_code == 0);
}

TEST_CASE("cli execute: bad input is exit 2 with one line, nothing written") {
  ScratchDir dir;
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"execute --import lacam " + data("follow.txt") + kOpen + " --radius 0.5 -o o.json",
       "give the robot with --model FILE or --v-max --a-max --d-max --turn-time"},
      {"execute --import lacam " + data("vertex.txt") + kOpen + kRobot + " -o o.json",
       "vertex.txt: /agents/1: agents 0 and 1 are both at cell (1, 0) at source time 1 s"},
      {"execute --import lacam " + data("follow.txt") + kOpen +
           " --radius 0.8 --v-max 2 --a-max 1 --d-max 1 --turn-time 1 -o o.json",
       "follow.txt: /agents/0: agent 0: a disk of radius 0.8 m does not fit at cell (0, 0)"},
      {"execute --import lacam " + data("follow.txt") + kOpen + kRobot + " --delay 2,1 -o o.json",
       "--delay: expected P,SECONDS with P in [0, 1]"},
      {"execute --import lacam " + data("follow.txt") + kOpen + kRobot + " --stats json",
       "--stats json: needs -o FILE"},
      {"execute " + data("backwards.json") + " -o o.json",
       "backwards.json: /agents/0/states/2: agent 0: time runs backwards: 0.5 s after 1 s"},
      {"execute --import lacam " + data("follow.txt") + kOpen + kRobot +
           " --delay 1,1e12 -o o.json",
       "--delay: expected P,SECONDS with P in [0, 1] and SECONDS in [0, 1e6], found '1,1e12'"},
      {"execute --import lacam " + data("follow.txt") + kOpen +
           " --radius 0.5 --v-max 2 --a-max 1e5 --d-max 1 --turn-time 1 -o o.json",
       "/model/a_max: must be in [0.001, 100], found 100000 (--a-max)"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args);
    const auto r = run_mapfkc(c.args, dir.path());
    check_refused(r, c.message, {dir / "o.json"});
  }
}

TEST_CASE("cli execute: bench's method execute runs, validates and writes its rows") {
  ScratchDir dir;
  REQUIRE(run_mapfkc("generate map --preset map1 -o m.map", dir.path()).exit_code == 0);
  const auto r = run_mapfkc(
      "bench --map m.map --agents 20 --speed-steps 0.5 --heuristics h2 --fixed-speeds 2"
      " --execute-speeds 2 -j 1 --csv b.csv",
      dir.path());
  CHECK(r.exit_code == 0);
  CHECK(has(r.out, "3 runs: 3 solved, 0 infeasible"));
  const std::string csv = mapfkc::test::slurp(dir / "b.csv");
  CHECK(has(csv, ",kinematic,h2,"));
  CHECK(has(csv, ",fixed,,"));
  CHECK(has(csv, ",execute,,"));
  const auto bad = run_mapfkc("bench --map m.map --agents 20 --execute-speeds 3", dir.path());
  check_refused(bad, "--execute-speeds");
  const auto help = run_mapfkc("execute --help", dir.path());
  CHECK(help.exit_code == 0);
  CHECK(has(help.out, "--turn-time"));
  CHECK(has(help.out, "--delay"));
}

TEST_CASE("cli execute --repair: rotations and swaps arrive, the repaired agents listed") {
  ScratchDir dir;
  for (const char* file : {"rotation.txt", "rotation4.txt", "swap.txt", "swap_blocked.txt"}) {
    CAPTURE(file);
    auto r = run_mapfkc(
        "execute --import lacam " + data(file) + kOpen + kRobot + " --repair -o out.json",
        dir.path());
    REQUIRE(r.exit_code == 0);
    CHECK(has(r.out, "deadlock: agents 0, 1"));
    CHECK(has(r.out, "repaired: agent 0 from cell ("));
    CHECK(has(r.out, "repaired: agent 1 from cell ("));
    r = run_mapfkc("validate out.json", dir.path());
    CHECK(r.exit_code == 0);
    CHECK(has(r.out, "0 violations"));
    fs::remove(dir / "out.json");
  }
  // --stats json: stdout is the JSON alone (deadlock and repair lines on stderr).
  auto r = run_mapfkc("execute --import lacam " + data("rotation.txt") + kOpen + kRobot +
                          " --repair --stats json -o out.json",
                      dir.path());
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.rfind("{", 0) == 0);
  CHECK(has(r.out, "\"repaired\": ["));
  CHECK(has(r.err, "deadlock: agents 0, 1, 2, 3"));
  CHECK(has(r.err, "repaired: agent"));
}

TEST_CASE("cli execute: an agent the plan has no path for stays parked and counts as stuck") {
  // `plan` keeps an agent without a path as one state at its start, listed
  // in planner.without_path: the executor parks it there, exit 1.
  ScratchDir dir;
  mapfkc::test::write_file(dir / "m.map",
                           "type octile\nheight 3\nwidth 5\nmap\n...@.\n...@.\n...@.\n");
  mapfkc::test::write_file(
      dir / "i.json",
      R"({"format": "mapfkc.instance", "version": 1, "map": "m.map", "model": {"radius": 0.5,)"
      R"( "v_max": 1, "a_max": 1, "d_max": 1, "turn_time": 1}, "agents": [{"id": 0, "start":)"
      R"( [0, 0], "goal": [2, 0]}, {"id": 1, "start": [0, 2], "goal": [4, 2]}]})");
  REQUIRE(run_mapfkc("plan --instance i.json --fixed-speed 1 -o p.json", dir.path()).exit_code ==
          1);
  const auto r = run_mapfkc("execute p.json --a-max 1 --d-max 1 -o e.json", dir.path());
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK(has(r.err, "the source has no path for 1 (planner.without_path): parked at the start"));
  CHECK(!std::filesystem::exists(dir / "e.json"));
  const auto json =
      run_mapfkc("execute p.json --a-max 1 --d-max 1 --stats json -o e.json --partial", dir.path());
  CHECK(json.exit_code == 1);
  CHECK(has(json.out, "\"parked\": [\n    1\n  ]"));
  // The partial plan: agent 0 arrives, agent 1's goal is its one violation.
  const auto v = run_mapfkc("validate e.json", dir.path());
  CHECK(v.exit_code == 1);
  CHECK(has(v.out, "infeasible: 2 agents"));
  CHECK(has(v.out, "by type: goal 1"));
}
