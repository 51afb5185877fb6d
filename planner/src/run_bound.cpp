#include "mapfkc/planner/run_bound.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "mapfkc/planner/direction.hpp"
#include "mapfkc/planner/time_interval.hpp"

namespace mapfkc::planner {

RunBound::RunBound(const StraightRunCosts& runs, int levels, double top_speed, double turn_time_s)
    : move_s_(kCellM / top_speed), turn_s_(turn_time_s), penalty_(static_cast<std::size_t>(levels)) {
  // cost(l, m) >= m cells at the top speed + penalty_[l], for every m >= 1.
  for (int l = 0; l < levels; ++l) {
    double least = kInfinity;
    for (int m = 1; m <= runs.max_cells(); ++m)
      least = std::min(least, runs.cost(l, m) - m * move_s_);
    penalty_[static_cast<std::size_t>(l)] = std::max(0.0, least);
  }
}

void RunBound::set_goal(const Grid& grid, const FreeSpace& free_space, Cell goal,
                        const ReservationTable& held) {
  width_ = grid.width();
  height_ = grid.height();
  const int cells = grid.cell_count();
  dist_.assign(static_cast<std::size_t>(cells) * 8, kInfinity);
  can_move_.assign(static_cast<std::size_t>(cells) * 4, false);
  for (int c = 0; c < cells; ++c) {
    const Cell at = grid.cell(c);
    for (int d = 0; d < kDirections; ++d) {
      if (!free_space.move_free(c, d)) continue;
      const int to = grid.index({at.x + kDirX[d], at.y + kDirY[d]});
      can_move_[static_cast<std::size_t>(c * 4 + d)] = !held.held(to);
    }
  }
  // Four edge weights, one FIFO queue each: every queue receives its keys
  // in order, so the least head is the least key (Dijkstra in O(1) a step).
  enum Edge { kStop, kTurn, kCruise, kStart };
  const std::array<double, 4> weight = {0.0, turn_s_, move_s_, penalty_[0] + move_s_};
  std::array<std::vector<std::pair<double, int>>, 4> queue;
  std::array<std::size_t, 4> head = {0, 0, 0, 0};
  auto relax = [&](int n, double d, Edge edge) {
    d += weight[edge];
    if (d < dist_[static_cast<std::size_t>(n)]) {
      dist_[static_cast<std::size_t>(n)] = d;
      queue[edge].emplace_back(d, n);
    }
  };
  const int g = grid.index(goal);
  for (int d = 0; d < kDirections; ++d) {
    relax(node(g, d, kRest), 0.0, kStop);
    relax(node(g, d, kRun), 0.0, kStop);
  }
  for (;;) {
    std::size_t which = queue.size();
    for (std::size_t q = 0; q < queue.size(); ++q) {
      if (head[q] == queue[q].size()) continue;
      if (which == queue.size() || queue[q][head[q]].first < queue[which][head[which]].first)
        which = q;
    }
    if (which == queue.size()) break;
    const auto [d, n] = queue[which][head[which]++];
    if (d > dist_[static_cast<std::size_t>(n)]) continue;
    const int cell = n / 8;
    const int dir = (n / 2) % 4;
    if (n % 2 == kRest) {
      // Forward into here: a turn in place, or a run that stops here.
      relax(node(cell, (dir + 1) % 4, kRest), d, kTurn);
      relax(node(cell, (dir + 3) % 4, kRest), d, kTurn);
      if (free_space.rest_free(cell) && !held.rest_held(cell)) relax(node(cell, dir, kRun), d, kStop);
      continue;
    }
    // Mid-run here, heading dir: from the cell behind, mid-run or starting
    // from rest there.
    const Cell at = grid.cell(cell);
    const int px = at.x - kDirX[dir];
    const int py = at.y - kDirY[dir];
    if (!grid.in_bounds(px, py)) continue;
    const int behind = grid.index({px, py});
    if (!can_move_[static_cast<std::size_t>(behind * 4 + dir)]) continue;
    relax(node(behind, dir, kRun), d, kCruise);
    relax(node(behind, dir, kRest), d, kStart);
  }
}

double RunBound::operator()(int cell, int dir, int level) const {
  if (level == 0) return dist_[static_cast<std::size_t>(node(cell, dir, kRest))];
  // Moving: at least one more cell straight on, within the run's penalty.
  if (!can_move_[static_cast<std::size_t>(cell * 4 + dir)]) return kInfinity;
  const int x = cell % width_ + kDirX[dir];
  const int y = cell / width_ + kDirY[dir];
  return move_s_ + penalty_[static_cast<std::size_t>(level)] +
         dist_[static_cast<std::size_t>(node(y * width_ + x, dir, kRun))];
}

}  // namespace mapfkc::planner
