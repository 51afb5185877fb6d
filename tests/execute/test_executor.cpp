#include <doctest/doctest.h>

#include <cstdint>
#include <string>

#include "execute_checks.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/execute/executor.hpp"
#include "mapfkc/generate/instance_generator.hpp"
#include "mapfkc/generate/warehouse_map.hpp"
#include "mapfkc/planner/planner.hpp"

using namespace mapfkc;
using namespace mapfkc::test;

namespace {

MapRef preset_map(const std::string& name) {
  MapRef map;
  map.grid = generate::warehouse_map(*generate::warehouse_preset(name));
  return map;
}

Plan planned(const Instance& instance, bool fixed_speed) {
  planner::PlannerOptions o;
  if (fixed_speed) o.fixed_speed = 2.0;
  planner::PlanResult r = planner::plan_instance(instance, o);
  REQUIRE(r.unsolved_ids.empty());
  return std::move(r.plan);
}

// A fixed-speed plan of a random instance on the paper's first map, with
// the paper's first model.
Plan fixed_speed_on_map1(int agents, std::uint64_t seed) {
  generate::InstanceSpec spec;
  spec.agents = agents;
  spec.seed = seed;
  return planned(generate::generate_instance(preset_map("map1"), spec), true);
}

// Starts down the left, goals down the right in reverse order, three
// cells apart, so every path crosses the others (the paper's instances put
// starts and goals beside shelves, where disks above half a cell do not fit).
Instance crossing_instance(double radius) {
  std::vector<std::string> rows(17, std::string(19, '.'));
  rows[7].replace(8, 3, "@@@");
  rows[8].replace(8, 3, "@@@");
  Instance instance;
  instance.map.grid = Grid(rows);
  instance.model = Model{radius, 2.0, 1.0, 1.0, 1.0};
  for (int i = 0; i < 5; ++i) {
    InstanceAgent a;
    a.id = i;
    a.start = {2, 2 + 3 * i};
    a.goal = {16, 14 - 3 * i};
    a.heading_deg = 90 * (i % 4);
    instance.agents.push_back(a);
  }
  return instance;
}

State at(double t, double x, double y, double heading = 0.0, double v = 0.0) {
  return State{t, x, y, heading, v};
}

// A classical plan on the open 4 x 4 map: one cell per second, written as
// the importers write it (speed jumps, instant turns).
Plan classical(const std::vector<std::vector<Cell>>& paths) {
  return grid_plan(std::vector<std::string>(4, "...."), paths);
}

// Agents 0-3 rotate round the 2 x 2 block at (1, 1), which no order of
// moves can drive; agent 4 passes below them and arrives.
Plan rotation_and_one() {
  return classical({{{1, 1}, {2, 1}},
                    {{2, 1}, {2, 2}},
                    {{2, 2}, {1, 2}},
                    {{1, 2}, {1, 1}},
                    {{0, 3}, {1, 3}, {2, 3}}});
}

}  // namespace

TEST_CASE("execute: random instances on the paper's maps, both settings, with and without delays") {
  const struct {
    const char* map;
    int agents;
  } cases[] = {{"map1", 40}, {"map2", 25}, {"map3", 20}};
  for (const auto& c : cases) {
    const MapRef map = preset_map(c.map);
    for (double radius : {0.3, 0.5}) {
      generate::InstanceSpec spec;
      spec.agents = c.agents;
      spec.seed = 7;
      spec.model = Model{radius, 2.0, 1.0, 1.0, 1.0};
      const Instance instance = generate::generate_instance(map, spec);
      for (bool fixed_speed : {true, false}) {
        const Plan source = planned(instance, fixed_speed);
        for (double p : {0.0, 0.3}) {
          CAPTURE(c.map);
          CAPTURE(radius);
          CAPTURE(fixed_speed);
          CAPTURE(p);
          execute::ExecuteOptions o = robot(radius);
          o.delays = {p, 2.0, 11};
          const execute::ExecuteResult r = execute::execute_plan(source, o);
          check_executed(source, r);
          if (p > 0.0) CHECK(r.stats.delays > 0);
        }
      }
    }
  }
}

TEST_CASE("execute: disks larger than half a cell, planned at their own radius") {
  for (double radius : {0.6, 0.75, 0.9}) {
    const Instance instance = crossing_instance(radius);
    for (bool fixed_speed : {true, false}) {
      const Plan source = planned(instance, fixed_speed);
      for (double p : {0.0, 0.4}) {
        CAPTURE(radius);
        CAPTURE(fixed_speed);
        CAPTURE(p);
        execute::ExecuteOptions o = robot(radius);
        o.delays = {p, 3.0, 5};
        check_executed(source, execute::execute_plan(source, o));
      }
    }
  }
}

TEST_CASE("execute: the executed plan's model is the robot's and the costs are its arrivals") {
  const Plan source = classical({{{0, 0}, {1, 0}, {2, 0}, {2, 1}}, {{3, 3}, {3, 3}, {2, 3}}});
  const execute::ExecuteResult r = execute::execute_plan(source, robot(0.5, 2.0, 1.0, 1.0, 1.0));
  check_executed(source, r);
  CHECK(r.plan.model == Model{0.5, 2.0, 1.0, 1.0, 1.0});
  CHECK(r.stats.source_sum_of_costs == 3.0 + 2.0);
  CHECK(r.stats.source_makespan == 3.0);
  // Agent 0: two cells east from rest to rest at a = d = 1 (2 * sqrt(2) s),
  // a quarter turn (1 s), one cell south (2 s). Agent 1 turns around (2 s), one cell (2 s).
  CHECK(r.plan.agents[0].states.back().t == doctest::Approx(2.0 * std::sqrt(2.0) + 1.0 + 2.0));
  CHECK(r.plan.agents[1].states.back().t == doctest::Approx(4.0));
  CHECK(r.stats.holds == 0);
}

TEST_CASE("execute: a follower waits until the previous visitor has left the cell") {
  // Agent 1 enters (1, 0) right behind agent 0; at radius 0.5 it may start
  // only once agent 0's disk has left the cell, i.e. reached (2, 0).
  const Plan source = classical({{{1, 0}, {2, 0}}, {{0, 0}, {1, 0}}});
  const execute::ExecuteResult r = execute::execute_plan(source, robot(0.5));
  check_executed(source, r);
  const std::vector<State>& follower = r.plan.agents[1].states;
  CHECK(follower[1].t == doctest::Approx(2.0));  // held at (0, 0) until agent 0 arrives
  CHECK(r.stats.holds == 1);
  CHECK(r.stats.hold_s == doctest::Approx(2.0));
  REQUIRE(r.stats.held_longest.size() == 1);
  CHECK(r.stats.held_longest[0].first == 1);
}

TEST_CASE("execute: a swap and a rotation are deadlocks, with their agents and cells") {
  const Plan swap = classical({{{0, 0}, {1, 0}}, {{1, 0}, {0, 0}}});
  execute::ExecuteResult r = execute::execute_plan(swap, robot(0.5));
  CHECK_FALSE(r.complete);
  REQUIRE(r.deadlocks.size() == 1);
  CHECK(r.deadlocks[0].agent_ids == std::vector<int>{0, 1});
  CHECK(r.deadlocks[0].cells == std::vector<Point>{{0, 0}, {1, 0}});
  CHECK(r.plan.agents.empty());
  CHECK(r.stats.stuck_ids == std::vector<int>{0, 1});

  const Plan rotation = rotation_and_one();
  execute::ExecuteOptions o = robot(0.5);
  o.partial = true;
  r = execute::execute_plan(rotation, o);
  CHECK_FALSE(r.complete);
  REQUIRE(r.deadlocks.size() == 1);
  CHECK(r.deadlocks[0].agent_ids == std::vector<int>{0, 1, 2, 3});
  CHECK(r.deadlocks[0].cells.size() == 4);
  CHECK(r.deadlocks[0].source_t == 0.0);
  CHECK(r.stats.stuck_ids == std::vector<int>{0, 1, 2, 3});
  // The partial plan: agent 4 arrives, the others stay put; only their goals are wrong.
  REQUIRE(r.plan.agents.size() == 5);
  const Report report = validator::validate(r.plan);
  CHECK(report.violations.size() == 4);
  for (const Violation& v : report.violations) CHECK(v.type == ViolationType::goal);
}

TEST_CASE("execute: bad input is one InputError naming agents and place") {
  auto message = [](const Plan& plan, const execute::ExecuteOptions& o) -> std::string {
    try {
      execute::execute_plan(plan, o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  auto has = [](const std::string& text, const std::string& part) {
    INFO(text);
    return text.find(part) != std::string::npos;
  };
  const execute::ExecuteOptions o = robot(0.5);
  CHECK(has(message(classical({{{0, 0}, {1, 0}}, {{0, 0}, {0, 1}}}), o),
            "agents 0 and 1 start in the same cell (0, 0)"));
  CHECK(has(message(classical({{{0, 0}, {1, 0}}, {{2, 0}, {1, 0}}}), o),
            "agents 0 and 1 end in the same cell (1, 0)"));
  CHECK(has(message(classical({{{0, 0}, {1, 0}, {1, 1}}, {{2, 0}, {1, 0}, {2, 0}}}), o),
            "are both at cell (1, 0) at source time 1 s"));
  // An agent parked at its goal that another later passes.
  CHECK(has(message(classical({{{1, 0}, {1, 0}, {1, 0}}, {{0, 0}, {0, 0}, {1, 0}, {2, 0}}}), o),
            "are both at cell (1, 0)"));
  Plan off = classical({{{0, 0}, {1, 0}}});
  off.agents[0].states[1].y = 0.25;
  CHECK(has(message(off, o), "moves diagonally"));
  Plan jump = classical({{{0, 0}, {1, 0}}});
  jump.agents[0].states.insert(jump.agents[0].states.begin() + 1, at(0.5, 0.5, 0.0));
  jump.agents[0].states.insert(jump.agents[0].states.begin() + 2, at(0.6, 0.5, 0.3));
  CHECK(has(message(jump, o), "changes direction at (0.5, 0)"));
  Plan far = classical({{{0, 0}, {1, 0}}});
  far.agents[0].states[1].x = 1e300;
  CHECK(has(message(far, o), "agent 0: the x 1e+300 is not a number within the plan bound of 1e9"));
  Plan goal = classical({{{0, 0}, {1, 0}}});
  goal.agents[0].goal = {3, 3};
  CHECK(has(message(goal, o), "is not at the goal (3, 3)"));
  Plan narrow = classical({{{0, 0}, {1, 0}}});
  narrow.map.grid = Grid({"....", "@@@@"});
  CHECK(has(message(narrow, robot(0.6)),
            "agent 0: a disk of radius 0.6 m does not fit at cell (0, 0)"));
  execute::ExecuteOptions unlimited = o;
  unlimited.model.a_max = std::nullopt;
  CHECK(has(message(classical({{{0, 0}, {1, 0}}}), unlimited), "--a-max"));
}

TEST_CASE("execute: the same input gives the same bytes, delays included") {
  const Plan source = fixed_speed_on_map1(30, 3);
  execute::ExecuteOptions o = robot(0.5);
  o.delays = {0.5, 1.5, 99};
  const std::string a = format_plan(execute::execute_plan(source, o).plan, "out.json");
  const std::string b = format_plan(execute::execute_plan(source, o).plan, "out.json");
  CHECK(a == b);
  o.delays.seed = 100;
  CHECK(format_plan(execute::execute_plan(source, o).plan, "out.json") != a);
}

TEST_CASE("execute: the source is checked before it is driven") {
  auto message = [](const Plan& plan, const execute::ExecuteOptions& o) -> std::string {
    try {
      execute::execute_plan(plan, o);
    } catch (const InputError& e) {
      return std::string(e.where()) + " " + e.what();
    }
    return "";
  };
  auto has = [](const std::string& text, const std::string& part) {
    INFO(text);
    return text.find(part) != std::string::npos;
  };
  const execute::ExecuteOptions o = robot(0.5);
  // Time that runs backwards: driven as read, the two would meet head-on.
  Plan backwards = classical({{{0, 0}, {1, 0}, {2, 0}}, {{3, 0}, {3, 1}}});
  backwards.agents[0].states[2].t = 0.5;
  CHECK(has(message(backwards, o), "/agents/0/states/2"));
  CHECK(has(message(backwards, o), "agent 0: time runs backwards: 0.5 s after 1 s at state 1"));
  Plan heading = classical({{{0, 0}, {1, 0}}});
  heading.agents[0].states[0].heading_deg = 360.0;
  CHECK(has(message(heading, o), "agent 0: the heading 360 is outside [0, 360)"));
  heading.agents[0].states[0].heading_deg = -90.0;
  CHECK(has(message(heading, o), "agent 0: the heading -90 is outside [0, 360)"));
  Plan nan = classical({{{0, 0}, {1, 0}}});
  nan.agents[0].states[1].t = std::nan("");
  CHECK(has(message(nan, o), "agent 0: the time nan is not a number within the plan bound"));
  Plan late = classical({{{0, 0}, {1, 0}}});
  late.agents[0].states[1].t = 2e9;
  CHECK(has(message(late, o), "agent 0: the time 2e+09 is not a number within the plan bound"));
  // Adjacent starts at r = 0.6 overlap (inside the map's border, where
  // such a disk fits); touching ones at r = 0.5 do not.
  auto on_open = [](Plan plan) {
    plan.map.grid = Grid(std::vector<std::string>(7, "......."));
    for (PlanAgent& a : plan.agents) {
      for (State& s : a.states) {
        s.x += 1;
        s.y += 1;
      }
      a.goal = {a.goal.x + 1, a.goal.y + 1};
    }
    return plan;
  };
  const Plan adjacent = on_open(classical({{{0, 0}, {0, 1}, {0, 2}}, {{1, 0}, {2, 0}, {3, 0}}}));
  CHECK(has(message(adjacent, robot(0.6)),
            "agents 0 and 1 start at (1, 1) and (2, 1), 1 m apart: disks of radius 0.6 m overlap "
            "there (the source is in collision at its start)"));
  CHECK(message(adjacent, robot(0.5)).empty());
  const Plan goals =
      on_open(classical({{{0, 0}, {0, 1}, {1, 1}, {1, 2}}, {{3, 0}, {3, 1}, {2, 1}, {2, 2}}}));
  CHECK(has(message(goals, robot(0.6)), "agents 0 and 1 end at (2, 3) and (3, 3), 1 m apart"));
  // Holds past the plan bound are refused; so are limits outside the planner's.
  execute::ExecuteOptions hold = o;
  hold.delays = {1.0, 1e12, 1};
  CHECK(has(message(classical({{{0, 0}, {1, 0}}}), hold), "seconds in [0, 1e+06]"));
  execute::ExecuteOptions steep = o;
  steep.model.a_max = 1e5;
  CHECK(has(message(classical({{{0, 0}, {1, 0}}}), steep),
            "must be in [0.001, 100], found 100000 (--a-max)"));
  steep.model.a_max = 100.0;
  steep.model.d_max = 1e-3;
  CHECK(has(message(classical({{{0, 0}, {1, 0}}}), steep), "limits too far apart"));
}

TEST_CASE("execute: limits at the bounds the executor accepts give plans that validate") {
  const Plan source = fixed_speed_on_map1(20, 5);
  const Model models[] = {{0.5, 2.0, 100.0, 100.0, 1.0},
                          {0.5, 1000.0, 100.0, 100.0, 0.0},
                          {0.3, 0.05, 0.001, 0.001, 1000},
                          {0.5, 2.0, 100.0, 5.0, 0.0},
                          {0.5, 1.0, 0.01, 0.01, 0.5}};
  for (const Model& m : models) {
    for (double p : {0.0, 0.5}) {
      CAPTURE(m.v_max);
      CAPTURE(*m.a_max);
      CAPTURE(p);
      execute::ExecuteOptions o;
      o.model = m;
      o.delays = {p, 3.0, 2};
      check_executed(source, execute::execute_plan(source, o));
    }
  }
}

TEST_CASE("execute: executing an executed plan keeps the first planner as the source") {
  const Plan source = classical({{{0, 0}, {1, 0}, {2, 0}, {2, 1}}, {{3, 3}, {3, 3}, {2, 3}}});
  Plan once = execute::execute_plan(source, robot(0.5)).plan;
  const Plan twice = execute::execute_plan(once, robot(0.5)).plan;
  CHECK(twice.planner["algorithm"] == "execute");
  CHECK(twice.planner["source"] == source.planner);
  // Only the figures of the drive itself differ: the second one's source is
  // the first one's result.
  Json once_rest = once.planner;
  Json twice_rest = twice.planner;
  once_rest.erase("execution");
  twice_rest.erase("execution");
  CHECK(twice_rest == once_rest);
  CHECK(twice.planner["execution"]["source_sum_of_costs"] ==
        once.planner["execution"]["sum_of_costs"]);
}

TEST_CASE("execute: the summary counts one population, the stuck ones apart") {
  // Agent 4 arrives; the rotation's four are stuck and their source costs
  // are counted apart, not in the sum before.
  const Plan rotation = rotation_and_one();
  execute::ExecuteOptions o = robot(0.5);
  o.partial = true;
  const execute::ExecuteResult r = execute::execute_plan(rotation, o);
  CHECK(r.stats.source_sum_of_costs == 2.0);
  CHECK(r.stats.stuck_source_sum_of_costs == 4.0);
  CHECK(r.stats.stretch == doctest::Approx(r.stats.sum_of_costs / 2.0));
  CHECK(r.stats.stuck_at_goal_ids.empty());
  // Two agents that swap away from their goals and back: stuck on their
  // own goal cells, which a partial plan ends them on (validate counts
  // them as arrived: its goal violations are the stuck ones not at goal).
  const Plan back = classical({{{0, 0}, {1, 0}, {0, 0}}, {{1, 0}, {0, 0}, {1, 0}}});
  const execute::ExecuteResult s = execute::execute_plan(back, o);
  CHECK(s.stats.stuck_ids == std::vector<int>{0, 1});
  CHECK(s.stats.stuck_at_goal_ids == std::vector<int>{0, 1});
  const Report report = validator::validate(s.plan);
  std::size_t goal_violations = 0;
  for (const Violation& v : report.violations) goal_violations += v.type == ViolationType::goal;
  CHECK(goal_violations == s.stats.stuck_ids.size() - s.stats.stuck_at_goal_ids.size());
  std::size_t rotation_goals = 0;
  for (const Violation& v : validator::validate(r.plan).violations)
    rotation_goals += v.type == ViolationType::goal;
  CHECK(rotation_goals == r.stats.stuck_ids.size());
}

TEST_CASE("execute: holds that would carry a time past the plan bound are refused") {
  // 2600 cells in a line, a hold of up to 1e6 s at every one: about 1.3e9 s.
  Plan plan;
  plan.map.grid = Grid(std::vector<std::string>(3, std::string(2600, '.')));
  plan.model = Model{0.5, 1.0, std::nullopt, std::nullopt, 0.0};
  PlanAgent a;
  a.id = 7;
  a.goal = {2599, 1};
  for (int x = 0; x < 2600; ++x) a.states.push_back(at(x, x, 1));
  plan.agents.push_back(a);
  execute::ExecuteOptions o = robot(0.5);
  o.delays = {1.0, 1e6, 3};
  try {
    execute::execute_plan(plan, o);
    FAIL("no InputError");
  } catch (const InputError& e) {
    const std::string text = e.what();
    INFO(text);
    CHECK(text.find("agent 7 would reach t = ") != std::string::npos);
    CHECK(text.find("past the plan bound of 1e9 s") != std::string::npos);
  }
  o.delays = {1.0, 1e5, 3};  // about 1.3e8 s: within the bound, and valid
  check_executed(plan, execute::execute_plan(plan, o));
}
