// The heuristics of Section 4.1 are admissible: never above the optimal
// single-agent cost found by an exhaustive search, from any state, at rest
// or moving, on small maps with obstacles; and tight where they should be.
#include <cmath>

#include "mapfkc/planner/goal_heuristic.hpp"
#include "search_reference.hpp"
#include "test_support.hpp"
#include "world.hpp"

using namespace mapfkc;
using namespace mapfkc::planner;

namespace {

struct Setup {
  const char* name;
  SpeedTransitions table;
  double turn;
};

std::vector<Setup> setups() {
  return {{"paper v2 a1 step 0.5", SpeedTransitions::kinematic(2, 1, 1, 0.5), 1.0},
          {"paper v3 a1.5 step 0.25", SpeedTransitions::kinematic(3, 1.5, 1.5, 0.25), 1.0},
          {"a != d, step 0.4", SpeedTransitions::kinematic(2, 1, 2, 0.4), 0.5},
          {"coarse step 0.66", SpeedTransitions::kinematic(2, 1, 1, 0.66), 1.0},
          {"trapezoid v0.5", SpeedTransitions::kinematic(0.5, 1, 1, 0.25), 1.0},
          {"no turn time", SpeedTransitions::kinematic(2, 1, 1, 0.5), 0.0},
          {"fixed speed 1", SpeedTransitions::fixed_speed(1.0), 1.0}};
}

}  // namespace

// Cells held for all time (unplanned agents' endpoints) are, for a disk of
// radius 0.5, what blocked cells are: the reference search sees them as
// obstacles, the bound that sees held cells as held.
std::vector<std::string> with_held_blocked(std::vector<std::string> rows, const Grid& grid,
                                           const std::vector<int>& held) {
  for (int c : held)
    rows[static_cast<std::size_t>(grid.cell(c).y)][static_cast<std::size_t>(grid.cell(c).x)] = '@';
  return rows;
}

TEST_CASE(
    "H1, H2, H3 and the bound that sees held cells never exceed the optimal cost to the goal") {
  std::uint64_t rng = 3;
  for (const Setup& s : setups()) {
    for (int map = 0; map < 4; ++map) {
      const std::vector<std::string> rows = map == 0
                                                ? std::vector<std::string>(5, std::string(12, '.'))
                                                : test::random_rows(12, 7, 18, rng);
      for (Heuristic kind : {Heuristic::h1, Heuristic::h2, Heuristic::h3}) {
        for (bool sees_held : {false, true}) {
          test::World w(rows, s.table, s.turn, kind);
          std::vector<int> held;
          if (sees_held) {
            for (int c = 2; c < w.grid.cell_count(); c += 9) {
              if (!w.grid.passable(w.grid.cell(c))) continue;
              held.push_back(c);
              w.reservations.hold_endpoint(c, +1);
            }
          }
          const test::World reference(with_held_blocked(rows, w.grid, held), s.table, s.turn, kind);
          const int levels = w.table.level_count();
          for (int goal_cell = 0; goal_cell < w.grid.cell_count(); goal_cell += 7) {
            const Cell goal = w.grid.cell(goal_cell);
            if (!reference.grid.passable(goal)) continue;
            const auto opt = test::optimal_cost_to_go(reference.grid, reference.free,
                                                      reference.table, reference.turn_s, goal);
            w.heuristic.set_goal(w.grid, w.free, goal, sees_held ? &w.reservations : nullptr);
            for (int cell = 0; cell < w.grid.cell_count(); ++cell) {
              if (!reference.grid.passable(w.grid.cell(cell))) continue;
              for (int dir = 0; dir < 4; ++dir) {
                for (int level = 0; level < levels; ++level) {
                  const double best = opt[static_cast<std::size_t>(
                      test::state_index(w.grid, cell, dir, level, levels))];
                  const double h = w.heuristic(w.grid.cell(cell), dir, level);
                  CAPTURE(s.name);
                  CAPTURE(map);
                  CAPTURE(static_cast<int>(kind));
                  CAPTURE(sees_held);
                  CAPTURE(cell);
                  CAPTURE(goal_cell);
                  CAPTURE(dir);
                  CAPTURE(level);
                  CHECK(h >= 0.0);
                  if (std::isfinite(best)) CHECK(h <= best + 1e-9);
                }
              }
            }
          }
        }
      }
    }
  }
}

// Around a wall of held cells the bound charges the detour's stops and
// turns, which the paper's straight-line bound cannot see.
TEST_CASE("the bound that sees held cells charges a detour's stops and turns") {
  const std::vector<std::string> rows(5, std::string(20, '.'));
  const SpeedTransitions table = SpeedTransitions::kinematic(2, 1, 1, 0.5);
  test::World w(rows, table, 1.0, Heuristic::h2);
  std::vector<int> wall;
  for (int y = 0; y < 4; ++y) wall.push_back(w.grid.index({10, y}));
  for (int c : wall) w.reservations.hold_endpoint(c, +1);
  const Cell goal{15, 0};
  w.heuristic.set_goal(w.grid, w.free, goal);
  const double paper = w.heuristic({5, 0}, 0, 0);
  w.heuristic.set_goal(w.grid, w.free, goal, &w.reservations);
  const double seen = w.heuristic({5, 0}, 0, 0);
  const test::World reference(with_held_blocked(rows, w.grid, wall), table, 1.0);
  const double best = test::optimal_cost_to_go(reference.grid, reference.free, reference.table, 1.0,
                                               goal)[static_cast<std::size_t>(
      test::state_index(reference.grid, reference.grid.index({5, 0}), 0, 0, table.level_count()))];
  CAPTURE(paper);
  CAPTURE(seen);
  CAPTURE(best);
  CHECK(paper < 9.0);  // 10 cells straight at the speed levels
  // Down to row 4, along it, up: 18 cells, three runs, at least two turns.
  CHECK(seen >= 18 * 0.5 + 3 * 1.5 + 2 * 1.0 - 1e-9);
  CHECK(seen <= best + 1e-9);
}

TEST_CASE(
    "tightness: on an open map H2 is exact for a straight run ahead, H1 is the continuous "
    "optimum") {
  test::World h2(std::vector<std::string>(3, std::string(30, '.')),
                 SpeedTransitions::kinematic(2, 1, 1, 0.5), 1.0, Heuristic::h2);
  test::World h1(std::vector<std::string>(3, std::string(30, '.')),
                 SpeedTransitions::kinematic(2, 1, 1, 0.5), 1.0, Heuristic::h1);
  const Cell goal{20, 1};
  const auto opt = test::optimal_cost_to_go(h2.grid, h2.free, h2.table, 1.0, goal);
  h2.heuristic.set_goal(h2.grid, h2.free, goal);
  h1.heuristic.set_goal(h1.grid, h1.free, goal);
  for (int x = 0; x < 20; ++x) {
    const int cell = h2.grid.index({x, 1});
    CHECK(
        h2.heuristic({x, 1}, 0, 0) ==
        doctest::Approx(opt[static_cast<std::size_t>(test::state_index(h2.grid, cell, 0, 0, 5))]));
  }
  // 20 cells from rest to rest at v_max 2, a = d = 1: 2 s up, 8 s at 2 m/s, 2 s down.
  CHECK(h1.heuristic({0, 1}, 0, 0) == doctest::Approx(12.0));
  CHECK(h2.heuristic({0, 1}, 0, 0) >= h1.heuristic({0, 1}, 0, 0));
  // Facing away: two quarter turns more.
  CHECK(h1.heuristic({0, 1}, 2, 0) == doctest::Approx(14.0));
  CHECK(h1.heuristic(goal, 3, 0) == 0.0);
}

TEST_CASE(
    "a moving agent must go on: with the goal just behind or beside it, it pays for stopping and "
    "turning") {
  test::World w(std::vector<std::string>(5, std::string(20, '.')),
                SpeedTransitions::kinematic(2, 1, 1, 0.5), 1.0, Heuristic::h1);
  const Cell goal{10, 2};
  w.heuristic.set_goal(w.grid, w.free, goal);
  // At the goal at 2 m/s heading east: 2 s to stop, two quarter turns, a cell back at least.
  const double at_goal = w.heuristic(goal, 0, 4);
  CHECK(at_goal >= 2.0 + 2.0 + 2.0);
  // Just past the goal, moving away.
  CHECK(w.heuristic({11, 2}, 0, 2) > w.heuristic({11, 2}, 2, 0));
}

TEST_CASE("least_stop_time: triangle, cruise, starting speed, unlimited limits") {
  CHECK(least_stop_time(0, 1, 2, 1, 1) == doctest::Approx(2.0));
  CHECK(least_stop_time(0, 10, 2, 1, 1) == doctest::Approx(2 + 3 + 2));
  CHECK(least_stop_time(2, 2, 2, 1, 1) == doctest::Approx(2.0));
  CHECK(std::isinf(least_stop_time(2, 1, 2, 1, 1)));
  CHECK(least_stop_time(0, 3, 1.5, kInfinity, kInfinity) == doctest::Approx(2.0));
  CHECK(least_stop_time(0, 0, 2, 1, 1) == 0.0);
}

// Consistency is what lets SIPP close a node for good: along every move of
// the domain, h never drops by more than the move's duration. An
// inconsistent bound still finds the optimum of A* with reopening, but this
// search never reopens, and its windows fragment.
TEST_CASE("H1, H2, H3 and the bound that sees held cells are consistent along every move") {
  std::uint64_t rng = 5;
  for (const Setup& s : setups()) {
    for (int map = 0; map < 3; ++map) {
      const std::vector<std::string> rows = test::random_rows(12, 7, map == 0 ? 0 : 15, rng);
      for (Heuristic kind : {Heuristic::h1, Heuristic::h2, Heuristic::h3}) {
        for (bool sees_held : {false, true}) {
          test::World w(rows, s.table, s.turn, kind);
          if (sees_held) {
            for (int c = 3; c < w.grid.cell_count(); c += 11) w.reservations.hold_endpoint(c, +1);
          }
          const Cell goal{5, 3};
          if (!w.grid.passable(goal)) continue;
          w.heuristic.set_goal(w.grid, w.free, goal, sees_held ? &w.reservations : nullptr);
          w.domain.set_agent(goal, 0, goal, w.heuristic);
          const int levels = w.table.level_count();
          std::vector<planner::SearchNode> out;
          const planner::Sipp no_search;  // every successor, none reached
          for (int cell = 0; cell < w.grid.cell_count(); ++cell) {
            if (!w.grid.passable(w.grid.cell(cell))) continue;
            for (int dir = 0; dir < 4; ++dir) {
              for (int level = 0; level < levels; ++level) {
                const bool rest = level == 0;
                planner::SearchNode node{0.0, 0.0, rest ? kInfinity : 0.0,
                                         0.0, -1,  w.domain.state_id(cell, dir, level),
                                         0,   rest};
                const double h = w.heuristic(w.grid.cell(cell), dir, level);
                if (!std::isfinite(h)) continue;
                out.clear();
                w.domain.successors(node, no_search, out);
                for (const planner::SearchNode& next : out) {
                  CAPTURE(s.name);
                  CAPTURE(static_cast<int>(kind));
                  CAPTURE(sees_held);
                  CAPTURE(cell);
                  CAPTURE(dir);
                  CAPTURE(level);
                  CAPTURE(next.state);
                  CHECK(h <= next.lo + w.domain.heuristic(next) + 1e-9);
                }
              }
            }
          }
        }
      }
    }
  }
}
