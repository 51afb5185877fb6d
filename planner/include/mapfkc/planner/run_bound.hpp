// A lower bound on an agent's time to its goal from the static map and the
// cells held for all time (the endpoints of agents not planned yet), for
// the option that lets the heuristic see endpoints (not the paper's).
//
// Any path is a sequence of straight runs from rest to rest with turns in
// place between them. A run of m cells takes at least m cells at the top
// speed plus the least acceleration penalty of any run (min over m of
// cost(0, m) - m / top speed), so a reverse Dijkstra over (cell, heading)
// at rest and mid-run, with those costs, bounds every path from below; it
// routes around held cells and obstacles, and charges each detour's stops,
// which the Manhattan bounds of Section 4.1 cannot see.
#pragma once

#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/planner/free_space.hpp"
#include "mapfkc/planner/reservation_table.hpp"
#include "mapfkc/planner/straight_run_costs.hpp"

namespace mapfkc::planner {

class RunBound {
 public:
  /// `runs` bounds straight runs per start level (H1's or H2's table).
  RunBound(const StraightRunCosts& runs, int levels, double top_speed, double turn_time_s);

  /// Runs the Dijkstra to `goal` around `held`'s held cells.
  void set_goal(const Grid& grid, const FreeSpace& free_space, Cell goal,
                const ReservationTable& held);

  /// The bound for (cell, heading, speed level); kInfinity where no path
  /// of the static map leads to the goal (a moving agent facing a wall).
  double operator()(int cell, int dir, int level) const;

 private:
  enum Layer { kRest = 0, kRun = 1 };  // mid-run: entered the cell moving, may stop or go on
  static int node(int cell, int dir, Layer layer) { return (cell * 4 + dir) * 2 + layer; }

  double move_s_;                // one cell at the top speed
  double turn_s_;                // one quarter turn
  std::vector<double> penalty_;  // per level: least extra time of the run under way
  int width_ = 0;
  std::vector<double> dist_;    // [node]
  std::vector<bool> can_move_;  // [cell * 4 + dir]: no held cell ahead
};

}  // namespace mapfkc::planner
