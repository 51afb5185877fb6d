// import/lorr_import.hpp: the three generations of the League of Robot
// Runners output, both action models, replayed from "start".
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/lorr_import.hpp"

using namespace mapfkc;
using namespace mapfkc::import;

namespace {

const std::string kData = std::string(MAPFKC_TEST_DATA) + "/import/";

MapRef lorr_map() { return map_ref_from_file(kData + "lorr.map"); }

Plan read(const std::string& name, double dt = 1.0, LorrPaths paths = LorrPaths::actual) {
  return read_lorr_output(kData + name, lorr_map(), dt, paths);
}

std::string error_of(const std::string& text) {
  try {
    parse_lorr_output(text, "out.json", lorr_map(), 1.0, LorrPaths::actual);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string minimal(const std::string& model, const std::string& path,
                    const std::string& extra = "") {
  return "{\"actionModel\":\"" + model + "\"," + extra +
         "\"teamSize\":1,\"start\":[[2,0,\"E\"]],\"actualPaths\":[\"" + path + "\"]}";
}

}  // namespace

TEST_CASE(
    "import lorr: 2023 MAPF_T replays F, R and C from the start with quarter turns per tick") {
  const Plan plan = read("lorr_2023.json");
  CHECK(plan.model.radius_m == import::defaults::kClassicalRadius);
  CHECK(plan.model.v_max == 1.0);
  CHECK_FALSE(plan.model.a_max.has_value());
  CHECK_FALSE(plan.model.d_max.has_value());
  CHECK(plan.model.turn_time_s == 1.0);
  CHECK(plan.planner["version"] == "2023");
  REQUIRE(plan.agents.size() == 2);
  // Agent 0: forward east one cell, then a clockwise quarter turn to south, then a wait.
  const std::vector<State> a{{0, 0, 2, 0, 0}, {0, 0, 2, 0, 1},  {1, 1, 2, 0, 1},
                             {1, 1, 2, 0, 0}, {2, 1, 2, 90, 0}, {3, 1, 2, 90, 0}};
  CHECK(plan.agents[0].states == a);
  CHECK(plan.agents[0].goal == Point{1, 2});
  // Agent 1 starts south (the writer's "S","W" fall-through), turns counter-clockwise to east.
  CHECK(plan.agents[1].states.front() == State{0, 1, 2, 90, 0});
  CHECK(plan.agents[1].states[4] == State{2, 1, 3, 0, 0});
  CHECK(plan.agents[1].goal == Point{2, 3});
}

TEST_CASE(
    "import lorr: 2024 reads the same paths and ignores schedules; dt scales time and speed") {
  const Plan y2023 = read("lorr_2023.json", 0.5);
  const Plan y2024 = read("lorr_2024.json", 0.5);
  CHECK(y2024.planner["version"] == "2024");
  REQUIRE(y2024.agents.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) CHECK(y2024.agents[i].states == y2023.agents[i].states);
  CHECK(y2024.model.v_max == 2.0);
  CHECK(y2024.model.turn_time_s == 0.5);
  CHECK(y2024.agents[0].states.back().t == 1.5);
}

TEST_CASE("import lorr: a straight run at one cell a tick is one piece, a wait one state") {
  // 2024: four cells east in four ticks, three waits: start (a speed jump),
  // arrive, stop, wait; no state at the cells passed on the way.
  Plan plan = parse_lorr_output(minimal("MAPF_T", "F,F,F,F,W,W,W", "\"version\":\"2024 LoRR\","),
                                "out.json", lorr_map(), 1.0, LorrPaths::actual);
  CHECK(plan.agents[0].states ==
        std::vector<State>{
            {0, 0, 2, 0, 0}, {0, 0, 2, 0, 1}, {4, 4, 2, 0, 1}, {4, 4, 2, 0, 0}, {7, 4, 2, 0, 0}});
  // 2026: ten ticks per action, a run of F is one piece too, across cells.
  plan =
      parse_lorr_output(minimal("MAPF_T", "[(0,2,0,0,0):(F 30,W 5)]", "\"version\":\"2026 LoRR\","),
                        "out.json", lorr_map(), 1.0, LorrPaths::actual);
  CHECK(plan.agents[0].states ==
        std::vector<State>{
            {0, 0, 2, 0, 0}, {0, 0, 2, 0, 1}, {3, 3, 2, 0, 1}, {3, 3, 2, 0, 0}, {3.5, 3, 2, 0, 0}});
}

TEST_CASE("import lorr: planner paths on request, T is a wait") {
  const Plan planned = read("lorr_2023.json", 1.0, LorrPaths::planner);
  CHECK(planned.planner["paths"] == "plannerPaths");
  CHECK(planned.agents[1].states == std::vector<State>{{0, 1, 2, 90, 0}, {3, 1, 2, 90, 0}});
  CHECK(planned.agents[0].states.back() == State{3, 1, 2, 90, 0});
}

TEST_CASE("import lorr: 2026 replays ticks from start, pauses mid-move, ignores segment heads") {
  const Plan plan = read("lorr_2026.json");
  CHECK(plan.planner["version"] == "2026");
  CHECK(plan.planner["agentMaxCounter"] == 2);
  const std::vector<State>& b = plan.agents[1].states;
  // Half a cell down in the first tick (0.5 s), paused for a tick, then the other half.
  const std::vector<State> start{{0, 1, 2, 90, 0},     {0, 1, 2, 90, 1},   {0.5, 1, 2.5, 90, 1},
                                 {0.5, 1, 2.5, 90, 0}, {1, 1, 2.5, 90, 0}, {1, 1, 2.5, 90, 1},
                                 {1.5, 1, 3, 90, 1},   {1.5, 1, 3, 90, 0}, {2.5, 1, 3, 0, 0}};
  REQUIRE(b.size() >= start.size());
  CHECK(std::vector<State>(b.begin(), b.begin() + 9) == start);
  CHECK(plan.agents[1].goal == Point{2, 3});
  // Agent 0's rotation spans the segment boundary: 45 degrees per tick.
  CHECK(plan.agents[0].states.back() == State{3, 1, 2, 90, 0});
  // A bad tick count in a head is refused: segments must be contiguous.
  CHECK(error_of(minimal("MAPF_T", "[(0,0,0,0,0):(F 1)][(2,0,0,0,0):(W 1)]",
                         "\"version\":\"2026 LoRR\",\"agentMaxCounter\":2,"))
            .find("/actualPaths/0: character 22: segment starts at tick 2") != std::string::npos);
}

TEST_CASE("import lorr: actionModel MAPF moves U = row - 1, D, L, R without orientation") {
  const Plan plan = read("lorr_mapf.json");
  CHECK(plan.model.turn_time_s == 0.0);
  REQUIRE(plan.agents.size() == 3);
  CHECK(plan.agents[0].goal == Point{1, 3});
  CHECK(plan.agents[1].goal == Point{2, 3});
  CHECK(plan.agents[2].goal == Point{3, 0});  // up to row 0, then left
  CHECK(plan.agents[2].states.front().heading_deg == 270.0);
}

TEST_CASE("import lorr: malformed files name the JSON path and the character") {
  CHECK(error_of("{").find("out.json: line 1") != std::string::npos);
  CHECK(error_of(minimal("MAPF_X", "F")).find("/actionModel: unknown action model") !=
        std::string::npos);
  CHECK(
      error_of(minimal("MAPF_T", "F,X")).find("/actualPaths/0: character 3: expected an action") !=
      std::string::npos);
  CHECK(error_of(minimal("MAPF_T", "F;F")).find("character 2: expected ','") != std::string::npos);
  CHECK(error_of(minimal("MAPF_T", "F", "\"version\":\"2025 LoRR\",")).find("/version") !=
        std::string::npos);
  CHECK(error_of(minimal("MAPF", "F")).find("U, D, L, R, W or T") != std::string::npos);
  CHECK(error_of("{\"actionModel\":\"MAPF_T\",\"teamSize\":2,\"start\":[[2,0,\"E\"]],"
                 "\"actualPaths\":[\"F\",\"F\"]}")
            .find("/start: teamSize says 2 agents, the file has only 1 starts") !=
        std::string::npos);
  CHECK(error_of("{\"actionModel\":\"MAPF_T\",\"teamSize\":1,\"start\":[[9,0,\"E\"]],"
                 "\"actualPaths\":[\"F\"]}")
            .find("/start/0: start (row 9, column 0) is outside") != std::string::npos);
  CHECK(error_of("{\"actionModel\":\"MAPF_T\",\"teamSize\":1,\"start\":[[2,0,\"Q\"]],"
                 "\"actualPaths\":[\"F\"]}")
            .find("/start/0/2: expected an orientation") != std::string::npos);
  CHECK(error_of("{\"actionModel\":\"MAPF_T\",\"teamSize\":1,\"start\":[[2,0,\"E\"]]}")
            .find("missing field \"actualPaths\"") != std::string::npos);
  const std::string v26 = "\"version\":\"2026 LoRR\",\"agentMaxCounter\":2,";
  CHECK(error_of(minimal("MAPF_T", "[(0,0,0,0,0):(F 99999999)]", v26)).find("larger than") !=
        std::string::npos);
  CHECK(error_of(minimal("MAPF_T", "[(0,0,0,0,0):(F 99999999999999999999)]", v26))
            .find("larger than") != std::string::npos);
  CHECK(error_of(minimal("MAPF_T", "[(0,0,0,0,0):(F1)]", v26)).find("expected ' '") !=
        std::string::npos);
  CHECK(error_of(minimal("MAPF_T", "F", "\"version\":\"2026 LoRR\",\"agentMaxCounter\":0,"))
            .find("/agentMaxCounter") != std::string::npos);
  CHECK_THROWS_AS(
      parse_lorr_output(minimal("MAPF_T", "F"), "o.json", lorr_map(), 1e308, LorrPaths::actual),
      InputError);
}

TEST_CASE("import lorr: random edits of a valid file are refused with InputError, never worse") {
  const std::string base = minimal("MAPF_T", "[(0,2,0,0,0):(F 2,W 1,R 2)]",
                                   "\"version\":\"2026 LoRR\",\"agentMaxCounter\":2,");
  const std::string alphabet = "[](),: 0123456789FRCWTUDL\"{}";
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text = base;
    for (int edits = 0; edits < 3; ++edits)
      text[rng() % text.size()] = alphabet[rng() % alphabet.size()];
    try {
      parse_lorr_output(text, "r.json", lorr_map(), 1.0, LorrPaths::actual);
    } catch (const InputError&) {
    }
  }
  CHECK(lorr_recognises(base));
}
