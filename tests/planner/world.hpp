// A single-agent planning world for the tests: a small grid, a transition
// table, a reservation table filled by hand, and the planner's domain and
// search over them.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mapfkc/planner/free_space.hpp"
#include "mapfkc/planner/goal_heuristic.hpp"
#include "mapfkc/planner/grid_domain.hpp"
#include "mapfkc/planner/reservation_table.hpp"
#include "mapfkc/planner/sipp.hpp"
#include "mapfkc/planner/speed_transitions.hpp"
#include "mapfkc/planner/straight_run_costs.hpp"
#include "mapfkc/planner/sweep.hpp"

namespace mapfkc::test {

struct World {
  World(std::vector<std::string> rows, planner::SpeedTransitions transitions, double turn,
        planner::Heuristic kind = planner::Heuristic::h2, double radius = 0.5)
      : grid(std::move(rows)),
        free(grid, radius),
        table(std::move(transitions)),
        sweeps(table, 2 * radius),
        reservations(grid.width(), grid.height(), 2 * radius),
        runs(table,
             kind == planner::Heuristic::h1 ? planner::StraightRunCosts::Kind::continuous
                                            : planner::StraightRunCosts::Kind::discrete,
             std::max(grid.width(), grid.height()) + 1),
        heuristic(kind, &runs, table.level_count(), table.top_speed(), turn),
        domain(grid, free, table, sweeps, reservations, turn),
        turn_s(turn) {}

  /// The earliest arrival at rest at the goal, or nothing.
  planner::SearchResult plan(Cell start, int dir, Cell goal, double arrival_resolution_s = 0.0,
                             double weight = 1.0) {
    heuristic.set_goal(grid, free, goal);
    domain.set_agent(start, dir, goal, heuristic);
    planner::SearchSettings settings;
    settings.arrival_resolution_s = arrival_resolution_s;
    settings.weight = weight;
    return sipp.search(domain, settings);
  }

  Grid grid;
  planner::FreeSpace free;
  planner::SpeedTransitions table;
  planner::TransitionSweeps sweeps;
  planner::ReservationTable reservations;
  planner::StraightRunCosts runs;
  planner::GoalHeuristic heuristic;
  planner::GridDomain domain;
  planner::Sipp sipp;
  double turn_s;
};

/// A random map of `width` x `height` with about `blocked_percent` blocked cells.
inline std::vector<std::string> random_rows(int width, int height, int blocked_percent,
                                            std::uint64_t& state) {
  auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<int>((state >> 33) % 100);
  };
  std::vector<std::string> rows(static_cast<std::size_t>(height),
                                std::string(static_cast<std::size_t>(width), '.'));
  for (auto& row : rows) {
    for (char& c : row) c = next() < blocked_percent ? '@' : '.';
  }
  return rows;
}

}  // namespace mapfkc::test
