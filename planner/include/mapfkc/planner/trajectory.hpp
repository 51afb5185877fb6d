// One agent's motion as the search found it: one-cell moves with their
// speed transitions and departure times, at rest in between where a move
// ends at speed 0. Turned into plan states (formats.md, "Plan: mapfkc.plan
// v1": one state per constant-acceleration phase, speed jumps for the
// baseline) and into the sweeping intervals it reserves (Section 3).
#pragma once

#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/planner/reservation_table.hpp"
#include "mapfkc/planner/speed_transitions.hpp"
#include "mapfkc/planner/sweep.hpp"

namespace mapfkc::planner {

struct TrajectoryMove {
  Cell from;
  int dir = 0;         // 0 E, 1 S, 2 W, 3 N
  int transition = 0;  // index in SpeedTransitions::all()
  double depart_s = 0.0;
};

struct Trajectory {
  Cell start;
  int start_dir = 0;
  std::vector<TrajectoryMove> moves;
  double arrival_s = 0.0;  // at rest at the goal; the agent's cost

  Cell goal() const;
};

/// Makes the times consistent to the last bit: a move that continues a
/// moving one departs exactly when that one arrives, no move departs before
/// the agent has arrived and turned, and arrival_s is the last arrival.
void normalize_times(Trajectory& trajectory, const SpeedTransitions& table, double turn_time_s);

/// The plan states: start, turns, waits, every phase end, speed jumps.
std::vector<State> trajectory_states(const Trajectory& trajectory, const SpeedTransitions& table,
                                     double turn_time_s);

/// Adds the trajectory's sweep: at rest at its start from time 0, each move,
/// at rest at its goal forever.
void reserve_trajectory(const Trajectory& trajectory, const SpeedTransitions& table,
                        const TransitionSweeps& sweeps, ReservationTable& reservations);

}  // namespace mapfkc::planner
