// The heuristics of Section 4.1 for one agent's goal: H1 and H2 bound each
// straight segment of a Manhattan path (stopping at each corner) plus the
// turns; H3 is a reverse Dijkstra from the goal over the static map at the
// top speed with infinite acceleration, computed once per goal. All three
// are admissible, also for an agent that is moving and must go straight on.
// An option (not the paper's) also takes RunBound, which routes around the
// cells held for all time (the endpoints of agents not planned yet) and
// charges every stop a detour forces: still admissible (the larger of two
// lower bounds), not the paper's ranking of nodes.
#pragma once

#include <memory>
#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/planner/free_space.hpp"
#include "mapfkc/planner/planner.hpp"
#include "mapfkc/planner/reservation_table.hpp"
#include "mapfkc/planner/run_bound.hpp"
#include "mapfkc/planner/speed_transitions.hpp"
#include "mapfkc/planner/straight_run_costs.hpp"

namespace mapfkc::planner {

class GoalHeuristic {
 public:
  /// H1/H2 use `runs` (built for the matching kind); H3 needs `free_space`
  /// and uses the table's top speed. `turn_time_s` is per 90 degrees. With
  /// `runs` (any kind) it can also see held cells; `levels` is the table's.
  GoalHeuristic(Heuristic kind, const StraightRunCosts* runs, int levels, double top_speed,
                double turn_time_s);

  /// Aims at a new goal (for H3 this runs the reverse Dijkstra). With
  /// `held`, also the larger of that and RunBound around its held cells
  /// (needs `runs`).
  void set_goal(const Grid& grid, const FreeSpace& free_space, Cell goal,
                const ReservationTable* held = nullptr);

  /// A lower bound on the time from (cell, heading dir, speed level) to
  /// rest at the goal.
  double operator()(Cell cell, int dir, int level) const;

 private:
  double manhattan(Cell cell, int dir, int level) const;
  double rest_bound(int dx, int dy, int dir) const;

  Heuristic kind_;
  const StraightRunCosts* runs_;
  int levels_;
  double top_speed_;
  double turn_s_;
  Cell goal_;
  int width_ = 0;
  std::vector<double> reverse_;  // H3: [cell * 4 + dir]
  bool sees_held_ = false;
  std::unique_ptr<RunBound> run_bound_;  // once a goal is set with held cells
};

}  // namespace mapfkc::planner
