#include "mapfkc/planner/run_bound.hpp"

#include <algorithm>

#include "fifo_dijkstra.hpp"
#include "mapfkc/planner/direction.hpp"
#include "mapfkc/planner/time_interval.hpp"

namespace mapfkc::planner {

RunBound::RunBound(const StraightRunCosts& runs, int levels, double top_speed, double turn_time_s)
    : move_s_(kCellM / top_speed),
      turn_s_(turn_time_s),
      penalty_(static_cast<std::size_t>(levels)) {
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
  const int cells = grid.cell_count();
  dist_.assign(static_cast<std::size_t>(cells) * 8, kInfinity);
  can_move_.assign(static_cast<std::size_t>(cells) * 4, false);
  for (int c = 0; c < cells; ++c) {
    const Cell at = grid.cell(c);
    for (int d = 0; d < kDirections; ++d) {
      if (!free_space.move_free(c, d)) continue;
      const int to = grid.index({at.x + kDirX[d], at.y + kDirY[d]});
      // A held endpoint closer than reach to `to` meets any move into it
      // (for r <= 0.5: the endpoint is `to`).
      can_move_[static_cast<std::size_t>(c * 4 + d)] = !held.rest_held(to);
    }
  }
  enum Edge : std::size_t { kStop, kTurn, kCruise, kStart };
  FifoDijkstra<4> dijkstra(dist_, {0.0, turn_s_, move_s_, penalty_[0] + move_s_});
  const int g = grid.index(goal);
  for (int d = 0; d < kDirections; ++d) {
    dijkstra.seed(node(g, d, kRest));
    dijkstra.seed(node(g, d, kRun));
  }
  dijkstra.run([&](int n, double d) {
    const int cell = n / 8;
    const int dir = (n / 2) % 4;
    if (n % 2 == kRest) {
      // Forward into here: a turn in place, or a run that stops here.
      dijkstra.relax(node(cell, (dir + 1) % 4, kRest), d, kTurn);
      dijkstra.relax(node(cell, (dir + 3) % 4, kRest), d, kTurn);
      if (free_space.rest_free(cell) && !held.rest_held(cell))
        dijkstra.relax(node(cell, dir, kRun), d, kStop);
      return;
    }
    // Mid-run here, heading dir: from the cell behind, mid-run or starting
    // from rest there.
    const Cell at = grid.cell(cell);
    const int px = at.x - kDirX[dir];
    const int py = at.y - kDirY[dir];
    if (!grid.in_bounds(px, py)) return;
    const int behind = grid.index({px, py});
    if (!can_move_[static_cast<std::size_t>(behind * 4 + dir)]) return;
    dijkstra.relax(node(behind, dir, kRun), d, kCruise);
    dijkstra.relax(node(behind, dir, kRest), d, kStart);
  });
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
