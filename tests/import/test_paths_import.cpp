#include <doctest/doctest.h>

#include "import_checks.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/map_file.hpp"
#include "mapfkc/import/paths_import.hpp"

using namespace mapfkc;
using namespace mapfkc::import;
using namespace mapfkc::test;

namespace {
MapRef grid() { return read_map_file(import_data("import_grid.map")); }
}  // namespace

TEST_CASE("eecbs paths import: (row,col) cells, waits repeat the cell, feasible as planned") {
  const Plan plan = read_agent_paths(import_data("eecbs/paths.txt"), grid(), 1.0);
  REQUIRE(plan.agents.size() == 3);
  CHECK(plan.model ==
        Model{import::defaults::kClassicalRadius, 1.0, std::nullopt, std::nullopt, 0.0});
  CHECK(plan.agents[0].goal == Point{4, 0});                         // (0,4): row 0, column 4
  CHECK(plan.agents[1].states[1] == State{2.0, 4, 2, 180, 0.0});     // waits two steps, facing west
  CHECK(plan.agents[2].states.back() == State{6.0, 2, 2, 90, 0.0});  // then one step south
  CHECK(violation_types(plan).empty());
}

TEST_CASE(
    "eecbs paths import: a colliding plan is infeasible, real limits add acceleration faults") {
  const Plan plan = read_agent_paths(import_data("eecbs/collide.txt"), grid(), 1.0);
  CHECK(violation_types(plan) == std::vector<std::string>{"collision"});
  validator::ValidatorOptions robot;
  robot.model.a_max = 1.0;
  robot.model.d_max = 1.0;
  const std::vector<std::string> types =
      violation_types(read_agent_paths(import_data("eecbs/paths.txt"), grid(), 1.0), robot);
  CHECK(std::count(types.begin(), types.end(), "acceleration") > 0);
}

TEST_CASE("eecbs paths import: malformed lines name the line and column") {
  CHECK(contains(input_error([] { read_agent_paths(import_data("eecbs/bad.txt"), grid(), 1.0); }),
                 "bad.txt: line 2, column 22: agent 1 jumps more than one cell"));
  auto error = [](const std::string& text) {
    return input_error([&] { parse_agent_paths(text, "p.txt", grid(), 1.0); });
  };
  CHECK(contains(error("Agent 0: (0,0)->(0,1)\nAgent 0: (2,0)\n"),
                 "p.txt: line 2, column 1: agent 0 appears twice"));
  CHECK(contains(error("Robot 0: (0,0)\n"), "line 1, column 1: expected 'Agent N"));
  CHECK(contains(error("Agent 0: (0,0)(0,1)\n"), "line 1, column 15: expected '->' between cells"));
  CHECK(contains(error("Agent 0: (0,x)\n"), "column: expected an integer"));
  CHECK(contains(error("Agent 0: (3,0)\n"), "is outside the 5x3 map"));
  CHECK(contains(error("\n\n"), "no 'Agent N: …' line"));
}
