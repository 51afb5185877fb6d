// What the executor keeps of a source plan: each agent's sequence of grid
// cells (waits and repeated cells dropped) and, along it, when the source
// reached each arc length, so the order of the agents in every cell can be
// read off the source's own timing (executor.hpp).
#pragma once

#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/motion.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::execute {

/// One move of the source's states, in arc length along the path (cell k of
/// the path is at arc k), timed by the plan's motion law between its two
/// states (format/motion.hpp), whose arc 0 is at s_begin.
struct SourcePiece {
  double s_begin = 0.0, s_end = 0.0;  // arc, cells
  MotionPiece law;                    // t_begin, t_end: the two states' times
};

struct SourcePath {
  std::vector<Cell> cells;          // c_0 = start ... c_n = goal, 4-neighbours in turn
  std::vector<double> arrive_t;     // per cell: first source time at its centre
  std::vector<double> leave_t;      // per cell: last source time at its centre before moving on
  std::vector<SourcePiece> pieces;  // the source's motion, in arc order
  double start_heading_deg = 0.0;
  double start_t = 0.0;
  double cost = 0.0;  // s, when the source reaches the goal for good
  /// The source has no path for it (its planner lists it in
  /// `planner.without_path`): it stays parked at its start, and counts as stuck.
  bool parked = false;

  int moves() const { return static_cast<int>(cells.size()) - 1; }
  /// When the source moves on from arc s (0 <= s < moves()): at a centre
  /// where it waits, the end of the wait.
  double time_at_arc(double s) const;
};

/// The cell sequence of every agent. InputError (file "plan", the agent's
/// JSON pointer) for states off the cell centres' lines, moves that are not
/// between 4-neighbours, a last state off the goal (unless the agent is one
/// the source has no path for: one state, listed in `planner.without_path`).
std::vector<SourcePath> read_source_paths(const Plan& plan);

/// InputError naming both agents, the cell and the time if two agents'
/// centres are ever in one cell at once in the source (a vertex conflict,
/// shared starts or goals, or one passing another's parked goal).
void check_source_collisions(const Plan& plan, const std::vector<SourcePath>& paths);

}  // namespace mapfkc::execute
