// The reservation table of prioritized planning (Section 3, rsrvTable): per
// cell, the sorted, disjoint open intervals during which planned agents
// sweep it, and the cells reserved for all time at the start and goal of
// agents not planned yet. Safe intervals are the gaps between reservations.
//
// For r <= 0.5 (reach 2r <= 1) one list per cell is the paper's table: a
// disk sweeps only the cells its centre passes, and two agents collide iff
// they sweep one cell at one time. Wider disks are judged between the disks
// themselves, not through a third cell both would touch (that doubles the
// reach and closes lanes the validator accepts). Three lists per cell then:
//  - near: a planned centre is closer than reach to the cell's centre (its
//    rests' footprints and its moves' sweeps). Exact for an agent at rest
//    there.
//  - rest: a planned agent rests on the cell. A move checks it over the
//    cells its own centre passes within reach: exact.
//  - pass: a planned agent moves with its centre within half a cell of the
//    cell's centre. A move checks it over the cells its centre passes
//    within reach + 0.5: the one bound that is not exact (by half a cell),
//    for two agents both moving.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "mapfkc/planner/interval_lists.hpp"
#include "mapfkc/planner/sweep.hpp"
#include "mapfkc/planner/time_interval.hpp"

namespace mapfkc::planner {

/// How far from a cell's centre a moving centre counts as passing it, for
/// the pass lists of disks wider than half a cell.
inline constexpr double kPassReachM = 0.5;

class ReservationTable {
 public:
  /// `reach_m` is 2r: the sweep distance of the collision model.
  ReservationTable(int width, int height, double reach_m);

  int width() const { return width_; }
  int height() const { return height_; }
  double reach_m() const { return reach_m_; }
  /// Cells a disk at rest sweeps around its own (just (0, 0) for r <= 0.5).
  const std::vector<CellOffset>& footprint() const { return footprint_; }
  /// Disks wider than half a cell: the three lists of the header comment.
  bool wide() const { return !trivial_footprint_; }

  /// Marks `cell` swept during the open interval (a planned centre closer
  /// than reach to it); merges with what touches it.
  void reserve(int cell, TimeInterval interval);
  /// A planned agent at rest on `cell` during the interval: its footprint
  /// swept, and (wide disks) the cell rested on.
  void reserve_rest(int cell, TimeInterval interval);
  /// Wide disks: a planned centre passing within kPassReachM of `cell`.
  void reserve_pass(int cell, TimeInterval interval);
  /// Reserves the sweep of a disk resting at `cell` for all time (+1) or
  /// releases it (-1): an endpoint of an agent that is not planned yet.
  void hold_endpoint(int cell, int delta);

  /// What a move checks at each cell its sweep (at reach) covers, sorted
  /// and disjoint: every sweep for r <= 0.5, the rests of wide disks.
  std::span<const TimeInterval> reserved(int cell) const {
    return trivial_footprint_ ? sweep_.of(index(cell)) : rest_.of(index(cell));
  }
  /// Reserved for all time, as `reserved` sees it.
  bool held(int cell) const {
    return trivial_footprint_ ? sweep_.held(index(cell)) : rest_.held(index(cell));
  }
  /// Wide disks: what a move checks at each cell its sweep at reach +
  /// kPassReachM covers (planned centres passing the cell).
  /// None for r <= 0.5.
  std::span<const TimeInterval> passing(int cell) const {
    if (trivial_footprint_) return {};
    return pass_.of(index(cell));
  }

  /// A hint that `cell` will be looked at soon (its intervals are fetched early).
  void prefetch(int cell) const {
    if (trivial_footprint_) {
      sweep_.prefetch(index(cell));
    } else {
      rest_.prefetch(index(cell));
    }
  }

  /// What an agent at rest at `cell` checks: every planned centre closer
  /// than reach to the cell's centre.
  std::span<const TimeInterval> rest_reserved(int cell) const { return sweep_.of(index(cell)); }
  bool rest_held(int cell) const { return sweep_.held(index(cell)); }

 private:
  static std::size_t index(int cell) { return static_cast<std::size_t>(cell); }
  bool in_map(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  int width_;
  int height_;
  double reach_m_;
  std::vector<CellOffset> footprint_;
  bool trivial_footprint_;
  IntervalLists sweep_;  // near, for wide disks
  IntervalLists rest_;   // only for wide disks
  IntervalLists pass_;   // only for wide disks
};

/// The safe interval of a sorted reservation list that contains time t
/// (closed, between two reservations), or the empty interval {1, 0} if t is
/// reserved.
TimeInterval safe_interval_at(std::span<const TimeInterval> reserved, double t);

}  // namespace mapfkc::planner
