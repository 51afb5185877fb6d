// Sweeping intervals (Section 2.2): the times during which a moving disk
// makes a cell unavailable. A cell is swept while the agent's centre is
// closer than `reach` = 2r to the cell's centre, i.e. while a disk of the
// same radius resting there would overlap the agent. Computed exactly for
// constant-acceleration straight motion, never sampled.
#pragma once

#include <span>
#include <vector>

#include "mapfkc/planner/speed_transitions.hpp"

namespace mapfkc::planner {

/// A cell relative to a move's source, in the move's frame: `along` the
/// direction of travel, `side` to its right (both in cells).
struct CellOffset {
  int along = 0;
  int side = 0;
  friend bool operator==(const CellOffset&, const CellOffset&) = default;
};

/// A cell a move sweeps and when, in seconds since departure. The sweep is
/// the open interval (t_begin, t_end); the agent is at rest at the source
/// before and at the target after, so consecutive sweeps join up.
struct SweptCell {
  CellOffset cell;
  double t_begin = 0.0;
  double t_end = 0.0;
};

/// Every cell a one-cell move with these phases sweeps (the move goes from
/// offset (0, 0) to (1, 0)), in order of `along`, then `side`.
std::vector<SweptCell> sweep_move(std::span<const Phase> phases, double reach_m);

/// The cells a disk at rest at (0, 0) sweeps: centres closer than reach.
std::vector<CellOffset> rest_footprint(double reach_m);

/// The sweep of every transition of a table, computed once per table.
class TransitionSweeps {
 public:
  TransitionSweeps(const SpeedTransitions& table, double reach_m);
  /// By the transition's index in table.all().
  std::span<const SweptCell> of(int transition) const {
    return sweeps_[static_cast<std::size_t>(transition)];
  }

 private:
  std::vector<std::vector<SweptCell>> sweeps_;
};

/// The time since departure at which a move with these phases has covered
/// `s_m` metres (0 <= s_m <= its length).
double time_at_distance(std::span<const Phase> phases, double s_m);

}  // namespace mapfkc::planner
