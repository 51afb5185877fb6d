#include <doctest/doctest.h>

#include "import_checks.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/libmrp_import.hpp"
#include "mapfkc/import/map_file.hpp"

using namespace mapfkc;
using namespace mapfkc::import;
using namespace mapfkc::test;

TEST_CASE(
    "libmrp import: the schedule with its input YAML, waits filled, an agent without a path") {
  const Plan plan = read_lmrp_schedule(import_data("libmrp/schedule.yaml"),
                                       import_data("libmrp/input.yaml"), 1.0);
  CHECK(plan.model ==
        Model{import::defaults::kClassicalRadius, 1.0, std::nullopt, std::nullopt, 0.0});
  CHECK(plan.map.embedded());
  CHECK(plan.map.grid.rows() == std::vector<std::string>{".....", ".@.@.", "....."});
  REQUIRE(plan.agents.size() == 3);
  CHECK(plan.planner["without_path"] == Json::array({2}));
  // agent1 waits at (4, 2) until t = 2, then moves one cell per step.
  const PlanAgent& a1 = plan.agents[1];
  CHECK(a1.states.front() == State{0.0, 4, 2, 180, 0.0});
  CHECK(a1.states[1] == State{2.0, 4, 2, 180, 0.0});
  CHECK(a1.states.back() == State{6.0, 0, 2, 180, 0.0});
  CHECK(a1.goal == Point{0, 2});
  // agent2 has no path: it stays at its start and misses its goal.
  CHECK(plan.agents[2].states.size() == 1);
  CHECK(plan.agents[2].goal == Point{2, 2});
  CHECK(violation_types(plan) == std::vector<std::string>{"goal"});
}

TEST_CASE("libmrp import: keys in any order, dt scales time, a .map as the map") {
  const Plan plan =
      read_lmrp_schedule(import_data("libmrp/schedule.yaml"), import_data("import_grid.map"), 0.5);
  CHECK(plan.model.v_max == 2.0);
  CHECK_FALSE(plan.map.embedded());
  REQUIRE(plan.agents.size() == 2);  // agent2's start is unknown: left out, still listed
  CHECK(plan.planner["without_path"] == Json::array({2}));
  CHECK(plan.agents[0].states.back().t == 2.0);
  CHECK(violation_types(plan).empty());
}

TEST_CASE("libmrp import: a colliding schedule is judged infeasible") {
  const Plan plan =
      read_lmrp_schedule(import_data("libmrp/collide.yaml"), import_data("import_grid.map"), 1.0);
  const std::vector<std::string> types = violation_types(plan);
  CHECK(std::count(types.begin(), types.end(), "collision") == 1);
}

TEST_CASE("libmrp import: malformed files name the line and column") {
  const std::string map = import_data("import_grid.map");
  CHECK(contains(
      input_error([&] { read_lmrp_schedule(import_data("libmrp/bad_jump.yaml"), map, 1.0); }),
      "bad_jump.yaml: line 4, column 7: agent0 jumps"));
  CHECK(contains(
      input_error([&] { read_lmrp_schedule(import_data("libmrp/bad_yaml.yaml"), map, 1.0); }),
      "malformed YAML"));
  const MapRef grid = read_map_file(map);
  CHECK(contains(
      input_error([&] { parse_lmrp_schedule("schedule:\n  robot1: []\n", "s.yaml", grid, {}, 1); }),
      "s.yaml: line 2, column 3: agent name 'robot1' is not of the form agentN"));
  CHECK(contains(input_error([&] {
                   parse_lmrp_schedule(
                       "schedule:\n  agent0:\n    - {x: 0, y: 0, t: 1}\n    - {x: 0, y: 0, t: 1}\n",
                       "s.yaml", grid, {}, 1);
                 }),
                 "must be >= 0 and increase"));
  CHECK(contains(input_error([&] {
                   parse_lmrp_schedule("schedule:\n  agent0:\n    - {x: 9, y: 0, t: 0}\n", "s.yaml",
                                       grid, {}, 1);
                 }),
                 "outside the map"));
  CHECK(contains(input_error([&] { parse_lmrp_schedule("[1, 2]", "s.yaml", grid, {}, 1); }),
                 "must be a mapping"));
  CHECK(contains(input_error([&] {
                   parse_lmrp_input("map:\n  dimensions: [2, 2]\n  obstacles:\n  - [5, 0]\n",
                                    "in.yaml");
                 }),
                 "in.yaml: line 4, column 5: obstacle (5, 0) is outside"));
}
