// A grid path sampled once per tick, written as mapfkc states: between two
// ticks an agent waits, turns in place over the tick, or moves straight at
// constant speed; starts and stops are speed jumps, turns the path does not
// time are instant (formats.md, "Speed jump" and "Instant turn"). Shared by
// every grid importer (lacam, LoRR, MAPF Tracker).
#pragma once

#include <optional>
#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::import {

/// The agent at one tick: a position in metres (a cell centre, or between
/// two for formats with sub-cell ticks) and, for formats that carry it, the
/// heading in degrees.
struct TickPose {
  double x = 0.0;
  double y = 0.0;
  std::optional<double> heading_deg;
  friend bool operator==(const TickPose&, const TickPose&) = default;
};

/// `poses[k]` is the agent at time k·tick_s (size ≥ 1). Either every pose has
/// a heading or none has:
/// - with headings, a change of heading at one place is a turn in place over
///   the tick; a move whose direction differs from the heading before or
///   after it gets an instant turn (which the validator judges);
/// - without, the agent starts facing its first move (east if it never
///   moves); a turn falls in the wait before the next move when there is one,
///   otherwise it is instant.
/// A state is written at each cell centre, at each change of motion and, for
/// turns, at each multiple of 90 degrees; consecutive waits are merged.
/// With StraightRuns::one_piece no state is written at the cell centres
/// a straight run at constant speed passes through: the run is one motion
/// piece (the validator judges it the same way, at a fraction of the
/// memory; only checks made per state, like a speed over the limit, count
/// it once rather than once per cell).
enum class StraightRuns { per_cell, one_piece };
std::vector<State> pose_path_states(const std::vector<TickPose>& poses, double tick_s,
                                    StraightRuns runs = StraightRuns::per_cell);

/// `path[k]` is the agent's cell at timestep k (k = 0 … size−1, size ≥ 1);
/// consecutive cells are equal (a wait) or 4-adjacent. pose_path_states
/// without headings.
std::vector<State> classical_path_states(const std::vector<Cell>& path, double dt_s);

/// Oriented cells per timestep (lacam with orientations, LoRR MAPF_T):
/// pose_path_states with headings.
struct OrientedCell {
  Cell cell;
  double heading_deg = 0.0;
};
std::vector<State> oriented_path_states(const std::vector<OrientedCell>& path, double dt_s);

}  // namespace mapfkc::import
