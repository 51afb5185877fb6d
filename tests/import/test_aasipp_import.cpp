#include <doctest/doctest.h>

#include "import_checks.hpp"
#include "mapfkc/import/aasipp_import.hpp"

using namespace mapfkc;
using namespace mapfkc::test;

TEST_CASE("aasipp import: each agent's own model, in-place rotations, an agent without a path") {
  const Plan plan = read_aasipp_log(import_data("aasipp/log.xml"), std::nullopt);
  REQUIRE(plan.agents.size() == 3);
  CHECK(plan.model == Model{0.3, 1.0, std::nullopt, std::nullopt, 1.0});  // agent 0's
  CHECK_FALSE(plan.agents[0].model.has_value());
  REQUIRE(plan.agents[1].model.has_value());
  CHECK(*plan.agents[1].model == Model{0.4, 2.0, std::nullopt, std::nullopt, 0.5});
  // agent 0 turns from east to north (270 here) in its one-second section.
  const std::vector<State>& a0 = plan.agents[0].states;
  CHECK(a0 == std::vector<State>{{0, 0, 2, 0, 0},
                                 {0, 0, 2, 0, 1},
                                 {3, 3, 2, 0, 1},
                                 {3, 3, 2, 0, 0},
                                 {4, 3, 2, 270, 0},
                                 {4, 3, 2, 270, 1},
                                 {6, 3, 0, 270, 1},
                                 {6, 3, 0, 270, 0}});
  CHECK(plan.planner["without_path"] == Json::array({2}));
  CHECK(plan.agents[2].states.size() == 1);
  // Under its own model only the unplanned agent is at fault: it never reaches its goal.
  CHECK(violation_types(plan) == std::vector<std::string>{"goal"});
  // A robot that turns twice as slowly cannot make agent 0's quarter turn in one second.
  validator::ValidatorOptions slow;
  slow.turn_time_s = 2.0;
  const std::vector<std::string> types = violation_types(plan, slow);
  CHECK(std::count(types.begin(), types.end(), "turn_rate") == 2);
}

TEST_CASE("aasipp import: a head-on pair collides, malformed numbers name the element") {
  const std::string map = import_data("import_grid.map");
  CHECK(violation_types(read_aasipp_log(import_data("aasipp/collide.xml"), map)) ==
        std::vector<std::string>{"collision"});
  CHECK(contains(input_error([&] { read_aasipp_log(import_data("aasipp/bad_number.xml"), map); }),
                 "(/root/log/agent): attribute movespeed: expected a finite number, found 'fast'"));
  CHECK(
      contains(input_error([&] { parse_aasipp_log("<root><log/></root>", "l.xml", std::nullopt); }),
               "give the map with --map"));
}
