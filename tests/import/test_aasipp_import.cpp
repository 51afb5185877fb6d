#include <doctest/doctest.h>

#include "import_checks.hpp"
#include "mapfkc/import/aasipp_import.hpp"

using namespace mapfkc;
using namespace mapfkc::import;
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
  slow.model.turn_time = 2.0;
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

TEST_CASE("aasipp import: its own example log is judged right, and the log is what is wrong") {
  // Instances/Examples/task_example_log.xml of PathPlanning/AA-SIPP-m
  // (commit 487a237): written on 2019-03-29 by the version whose
  // calcHeading added 180 degrees for a move down the rows, fixed on
  // 2019-04-08 ("Heading bug fix", c1c5094: 360 minus the angle). Agent 6
  // starts facing west (180) and first moves 7 columns east and 1 row down:
  // its true heading is 351.87, the log's 188.13, so the planner budgeted an
  // 8.13-degree turn (0.226 s at 36 deg/s) for a 171.87-degree one.
  const std::string folder = import_data("aasipp/example/");
  const Plan plan = read_aasipp_log(folder + "task_example_log.xml", folder + "map_example.xml");
  REQUIRE(plan.agents.size() == 7);
  const Report report = validator::validate(plan, {});
  REQUIRE(report.violations.size() == 1);
  const Violation& v = report.violations[0];
  CHECK(v.type == ViolationType::turn_rate);
  CHECK(v.agents == std::vector<int>{6});
  REQUIRE(v.limit.has_value());
  REQUIRE(v.value.has_value());
  CHECK(*v.limit == doctest::Approx(36.0));
  CHECK(*v.value == doctest::Approx(171.8699 / 0.22583617).epsilon(1e-4));
  // No other agent breaks a limit of its own.
}
