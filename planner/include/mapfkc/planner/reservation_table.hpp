// The reservation table of prioritized planning (Section 3, rsrvTable): per
// cell, the sorted, disjoint open intervals during which planned agents
// sweep it, and the cells reserved for all time at the start and goal of
// agents not planned yet. Safe intervals are the gaps between reservations.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "mapfkc/planner/interval_lists.hpp"
#include "mapfkc/planner/sweep.hpp"
#include "mapfkc/planner/time_interval.hpp"

namespace mapfkc::planner {

class ReservationTable {
 public:
  /// `reach_m` is 2r: the sweep distance of the collision model.
  ReservationTable(int width, int height, double reach_m);

  int width() const { return width_; }
  int height() const { return height_; }
  /// Cells a disk at rest sweeps around its own (just (0, 0) for r <= 0.5).
  const std::vector<CellOffset>& footprint() const { return footprint_; }

  /// Marks `cell` swept during the open interval; merges with what touches it.
  void reserve(int cell, TimeInterval interval);
  /// Reserves the sweep of a disk resting at `cell` for all time (+1) or
  /// releases it (-1): an endpoint of an agent that is not planned yet.
  void hold_endpoint(int cell, int delta);

  /// Swept intervals of planned agents at this cell, sorted and disjoint.
  std::span<const TimeInterval> reserved(int cell) const { return sweep_.of(index(cell)); }
  /// Reserved for all time (an unplanned agent's endpoint sweeps it).
  bool held(int cell) const { return sweep_.held(index(cell)); }

  /// A hint that `cell` will be looked at soon (its intervals are fetched early).
  void prefetch(int cell) const { sweep_.prefetch(index(cell)); }

  /// The same for an agent at rest at `cell`: the union over its footprint.
  std::span<const TimeInterval> rest_reserved(int cell) const {
    return trivial_footprint_ ? reserved(cell) : rest_.of(index(cell));
  }
  bool rest_held(int cell) const {
    return trivial_footprint_ ? held(cell) : rest_.held(index(cell));
  }

 private:
  static std::size_t index(int cell) { return static_cast<std::size_t>(cell); }
  bool in_map(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  int width_;
  int height_;
  std::vector<CellOffset> footprint_;
  bool trivial_footprint_;
  IntervalLists sweep_;
  IntervalLists rest_;  // only with a wider footprint
};

/// The safe interval of a sorted reservation list that contains time t
/// (closed, between two reservations), or the empty interval {1, 0} if t is
/// reserved.
TimeInterval safe_interval_at(std::span<const TimeInterval> reserved, double t);

}  // namespace mapfkc::planner
