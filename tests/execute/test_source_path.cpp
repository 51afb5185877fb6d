// The executor's reading of its source (execute/source_path.hpp): the time
// at which the source reaches each cell is the plan's motion law's.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mapfkc/execute/source_path.hpp"
#include "mapfkc/format/motion.hpp"

using namespace mapfkc;

namespace {

/// One agent along a free row of 7 cells, through `states`.
Plan row_plan(std::vector<State> states) {
  Plan plan;
  plan.map.grid = Grid({std::string(7, '.')});
  PlanAgent agent;
  agent.goal = {states.back().x, states.back().y};
  agent.states = std::move(states);
  plan.agents.push_back(agent);
  return plan;
}

}  // namespace

TEST_CASE(
    "source path: the source's cell times are the motion law's, stretched where inconsistent") {
  // From rest to 2 m/s over two cells, a cruise, then two cells whose speeds
  // (2 -> 1 m/s over 2 s) say 3 m: the law stretches that move by 2/3.
  const std::vector<State> states{
      {0, 0, 0, 0, 0}, {2, 2, 0, 0, 2}, {3, 4, 0, 0, 2}, {5, 6, 0, 0, 1}};
  const Plan plan = row_plan(states);
  const execute::SourcePath path = execute::read_source_paths(plan).at(0);
  REQUIRE(path.cells.size() == 7);
  // s = τ²/2 reaches cell 1 at τ = √2.
  CHECK(path.arrive_t[1] == doctest::Approx(std::sqrt(2.0)));
  CHECK(path.arrive_t[2] == 2.0);
  CHECK(path.arrive_t[3] == doctest::Approx(2.5));
  // Stretched: s = 4τ/3 − τ²/6 reaches 1 m at τ = 4 − √10 (uniform would say 1 s).
  CHECK(path.arrive_t[5] == doctest::Approx(3.0 + 4.0 - std::sqrt(10.0)));
  CHECK(path.arrive_t[6] == 5.0);
  const MotionPiece last = segment_piece(states[2], states[3]);
  CHECK(path.arrive_t[5] == last.time_at_arc(1.0));
  CHECK(path.time_at_arc(4.5) == last.time_at_arc(0.5));
  CHECK(path.time_at_arc(0.5) == segment_piece(states[0], states[1]).time_at_arc(0.5));
}
