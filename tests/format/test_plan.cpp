#include "mapfkc/format/plan.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using mapfkc::test::expect_input_error;

namespace {

// The example of formats.md, with an embedded map.
const std::string kSpecExample = R"({"format": "mapfkc.plan", "version": 1,
 "map": {"width": 5, "height": 3, "rows": [".....", ".....", "....."]},
 "model": {"radius": 0.5, "v_max": 2.0, "a_max": 1.0, "d_max": 1.0, "turn_time": 1.0},
 "planner": {"algorithm": "sipp-mapfkc", "speed_step": 0.5, "heuristic": "h2"},
 "agents": [
   {"id": 0, "goal": [3, 1],
    "states": [[0.0, 1, 1, 0, 0.0],
               [1.5, 1, 1, 0, 0.0],
               [3.5, 2, 1, 0, 1.0],
               [5.5, 3, 1, 0, 0.0]]}
 ]})";

std::string with_agents(const std::string& agents) {
  return R"({"format": "mapfkc.plan", "version": 1, "map": {"width": 5, "height": 3, "rows": [".....", ".....", "....."]},
    "model": {"radius": 0.5, "v_max": 2.0, "a_max": null, "d_max": null, "turn_time": 1.0}, "agents": )" +
         agents + "}";
}

}  // namespace

TEST_CASE("the spec's example plan is read") {
  const Plan p = parse_plan(kSpecExample, "plan.json");
  REQUIRE(p.agents.size() == 1);
  CHECK(p.agents[0].goal == Point{3, 1});
  REQUIRE(p.agents[0].states.size() == 4);
  CHECK(p.agents[0].states[2] == State{3.5, 2, 1, 0, 1.0});
  CHECK(p.planner["heuristic"] == "h2");
  CHECK(p.state_count() == 4);
}

TEST_CASE(
    "a plan is written deterministically: one state per line, identical bytes on a round trip") {
  const Plan p = parse_plan(kSpecExample, "plan.json");
  const std::string text = format_plan(p, "out/plan.json");
  CHECK(text.find("\n        [1.5, 1.0, 1.0, 0.0, 0.0],\n") != std::string::npos);
  CHECK(text.find(R"("goal": [3, 1])") != std::string::npos);
  const Plan again = parse_plan(text, "plan.json");
  CHECK(format_plan(again, "out/plan.json") == text);
}

TEST_CASE("null limits are kept as null") {
  const Plan p = parse_plan(
      with_agents(R"([{"id": 1, "goal": [0, 0], "states": [[0, 0, 0, 0, 0]]}])"), "p.json");
  CHECK_FALSE(p.model.a_max);
  CHECK(format_plan(p, "p.json").find(R"("a_max": null)") != std::string::npos);
}

TEST_CASE("malformed plans are refused with the JSON path") {
  expect_input_error(
      [] { parse_plan(with_agents(R"([{"id": 0, "goal": [0, 0], "states": []}])"), "plan.json"); },
      "plan.json: /agents/0/states: expected an array of at least 1 elements");
  expect_input_error(
      [] {
        parse_plan(with_agents(R"([{"id": 0, "goal": [0, 0], "states": [[0, 0, 0, 0]]}])"),
                   "plan.json");
      },
      "plan.json: /agents/0/states/0: a state must be five numbers");
  expect_input_error(
      [] {
        parse_plan(
            with_agents(
                R"([{"id": 0, "goal": [0, 0], "states": [[0, 0, 0, 0, 0], [1, 0, "x", 0, 0]]}])"),
            "plan.json");
      },
      "plan.json: /agents/0/states/1/2: expected a number, found a string");
  expect_input_error(
      [] {
        parse_plan(with_agents(R"([{"id": 0, "goal": [0, 0], "states": [[1e999, 0, 0, 0, 0]]}])"),
                   "plan.json");
      },
      "not a finite number");
  expect_input_error(
      [] {
        parse_plan(
            with_agents(
                R"([{"id": 3, "goal": [0, 0], "states": [[0, 0, 0, 0, 0]]}, {"id": 3, "goal": [1, 0], "states": [[0, 1, 0, 0, 0]]}])"),
            "plan.json");
      },
      "plan.json: /agents/1/id: duplicate agent id 3");
  expect_input_error(
      [] { parse_plan(with_agents(R"([{"id": 0, "states": [[0, 0, 0, 0, 0]]}])"), "plan.json"); },
      "/agents/0: missing field \"goal\"");
  expect_input_error([] { parse_plan(with_agents(R"({"id": 0})"), "plan.json"); },
                     "/agents: expected an array, found an object");
  expect_input_error(
      [] { parse_plan(R"({"format": "mapfkc.plan", "version": "1"})", "plan.json"); },
      "/version: expected a number, found a string");
}

TEST_CASE("a well-formed but physically wrong plan is read, for the validator to judge") {
  // Time goes backwards, a negative speed, a heading of 400 and a state off the map.
  const Plan p = parse_plan(with_agents(R"([{"id": 0, "goal": [9, 9],
      "states": [[5, 0, 0, 400, -1], [1, 20, -3, 0, 7]]}])"),
                            "plan.json");
  CHECK(p.agents[0].states.size() == 2);
}

TEST_CASE("an id too large for an integer is out of range, not 'expected an integer'") {
  expect_input_error(
      [&] {
        parse_plan(
            with_agents(R"([{"id": 1099511627776, "goal": [0, 0], "states": [[0, 0, 0, 0, 0]]}])"),
            "p.json");
      },
      "p.json: /agents/0/id: 1099511627776 is out of range (integers here lie between -2147483648 "
      "and 2147483647)");
  expect_input_error(
      [&] {
        parse_plan(with_agents(R"([{"id": 1.5, "goal": [0, 0], "states": [[0, 0, 0, 0, 0]]}])"),
                   "p.json");
      },
      "p.json: /agents/0/id: expected an integer, found 1.5");
}
