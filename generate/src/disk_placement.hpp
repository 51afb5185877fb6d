// Starts and goals for disks wider than half a cell (radius R > 0.5): each
// rests on a cell centre where the disk is clear of blocked cells and of
// the map's edge, every two endpoints of different agents are at least 2R
// apart, and every agent can still drive from its start to its goal
// keeping 2R from every other agent's start and goal (well-formed for
// disks). Grid centres are integer points, so a one-cell move comes
// closest to another centre at one of its ends: a cell closer than 2R to
// another agent's endpoint is closed to an agent, and a move is open when
// both its cells are and the swept disk clears the map.
#pragma once

#include <vector>

#include "mapfkc/format/disk_fit.hpp"
#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/instance.hpp"
#include "mapfkc/generate/instance_generator.hpp"

namespace mapfkc::generate {

/// The largest radius a disk resting on some cell centre of the map can
/// have without overlapping a blocked cell or leaving the map, when it is
/// below `below` (m); otherwise `below`.
double widest_radius(const Grid& grid, double below);

/// Places agents one at a time for disks of radius > 0.5, keeping the
/// rules of the header comment.
class DiskPlacement {
 public:
  DiskPlacement(const Grid& grid, const DiskFit& fit, double radius_m);

  /// The disk fits `cell` and no endpoint placed so far is closer than 2R.
  bool free_for_endpoint(int cell) const;
  /// Adds `a` to `agents` if its endpoints are free for it (its own two
  /// may be close), every agent stays well-formed with it, and the open
  /// cells lose at most `max_lost_cycles` independent cycles (E - V + C of
  /// their graph): a disk parked in a one-lane aisle cuts it, and a map
  /// has only so many cuts to give before someone is walled in.
  bool try_add(std::vector<InstanceAgent>& agents, const InstanceAgent& a, long max_lost_cycles);
  /// Adds every agent without a check (for ill_formed_disks).
  void add_all(const std::vector<InstanceAgent>& agents);
  /// Agent `i`'s endpoints fit the map and no other agent's is closer than 2R.
  bool endpoints_fit(const std::vector<InstanceAgent>& agents, std::size_t i) const;
  /// Agent `i` of `agents` (all added) can drive from start to goal.
  bool linked(const std::vector<InstanceAgent>& agents, std::size_t i) const;

 private:
  void close(const InstanceAgent& a, std::size_t agent, bool add);
  void relabel();
  bool open_to(int cell, std::size_t agent) const;
  void reach_from(Cell from, std::size_t agent, std::vector<int>& labels,
                  std::vector<int>& cells) const;

  const Grid& grid_;
  const DiskFit& fit_;
  std::vector<Cell> zone_;                    // offsets closer than 2R
  std::vector<std::vector<std::size_t>> by_;  // per cell: agents with an endpoint closer than 2R
  std::vector<int> label_;                    // components of cells open to all, else -1
  std::size_t agents_ = 0;
  long cycles_ = 0;  // independent cycles of the open cells' graph, as relabel() found
};

}  // namespace mapfkc::generate
