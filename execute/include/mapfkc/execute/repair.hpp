// Repair (`execute --repair`): what the executor does with the agents a
// deadlock leaves standing. Once every other agent has arrived and parked,
// the stuck ones move one at a time, each on a shortest grid path around
// every other disk at rest; a cycle with no agent able to reach its goal is
// broken by moving one of its agents aside to the nearest cell from which
// the agent it blocked can go. Only one disk moves at any moment and its
// path keeps its tiles (footprint.hpp) off every resting disk's, so the
// collision argument is the order's own. The cost is not optimised: the
// point is that every agent arrives and the plan validates.
#pragma once

#include <vector>

#include "mapfkc/execute/footprint.hpp"
#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/model.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::execute {

/// Where an agent's repaired path begins: the cell it stood at and when it
/// moves off.
struct Repaired {
  int agent_id = 0;
  Cell cell;
  double t = 0.0;  // s
};

struct RepairInput {
  const Grid* grid = nullptr;
  const Tiling* tiling = nullptr;
  Model model;              // a_max and d_max set
  std::vector<int> ids;     // per agent
  std::vector<Cell> goals;  // per agent
  std::vector<bool> stuck;  // per agent: still to bring to its goal
};

struct RepairResult {
  std::vector<Repaired> repaired;    // in the order they first move
  std::vector<int> unreachable_ids;  // sorted: no way found to their goals
};

/// Appends to `states` (per agent, each ending at rest at a cell centre;
/// the stuck agents where they stopped, the others at their goals) the
/// moves that bring the stuck agents home, from the latest time of any
/// state on.
RepairResult repair_stuck(const RepairInput& input, std::vector<std::vector<State>>& states);

}  // namespace mapfkc::execute
