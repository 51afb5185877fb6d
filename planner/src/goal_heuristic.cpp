#include "mapfkc/planner/goal_heuristic.hpp"

#include <algorithm>
#include <cassert>
#include <cstdlib>

#include "fifo_dijkstra.hpp"
#include "mapfkc/planner/direction.hpp"
#include "mapfkc/planner/time_interval.hpp"

namespace mapfkc::planner {
namespace {

int direction_of(int dx, int dy) {
  if (dx > 0) return 0;
  if (dy > 0) return 1;
  if (dx < 0) return 2;
  return 3;
}

}  // namespace

GoalHeuristic::GoalHeuristic(Heuristic kind, const StraightRunCosts* runs, int levels,
                             double top_speed, double turn_time_s)
    : kind_(kind), runs_(runs), levels_(levels), top_speed_(top_speed), turn_s_(turn_time_s) {
  assert(kind == Heuristic::h3 || runs != nullptr);
}

void GoalHeuristic::set_goal(const Grid& grid, const FreeSpace& free_space, Cell goal,
                             const ReservationTable* held) {
  goal_ = goal;
  width_ = grid.width();
  sees_held_ = held != nullptr;
  if (sees_held_) {
    assert(runs_ && "built with the runs the bound needs");
    // Built on first use: only the option needs it.
    if (!run_bound_) run_bound_ = std::make_unique<RunBound>(*runs_, levels_, top_speed_, turn_s_);
    run_bound_->set_goal(grid, free_space, goal, *held);
  }
  if (kind_ != Heuristic::h3) return;
  // H3: reverse Dijkstra over (cell, heading): a move costs 1/top speed, a
  // quarter turn turn_time. dist(c, d) = least time from (c, d) to the goal.
  reverse_.assign(static_cast<std::size_t>(grid.cell_count()) * kDirections, kInfinity);
  enum Edge : std::size_t { kMove, kTurn };
  FifoDijkstra<2> dijkstra(reverse_, {kCellM / top_speed_, turn_s_});
  const int g = grid.index(goal);
  for (int d = 0; d < kDirections; ++d) dijkstra.seed(g * kDirections + d);
  dijkstra.run([&](int id, double dist) {
    const int cell = id / kDirections;
    const int dir = id % kDirections;
    dijkstra.relax(cell * kDirections + (dir + 1) % kDirections, dist, kTurn);
    dijkstra.relax(cell * kDirections + (dir + 3) % kDirections, dist, kTurn);
    // Predecessor: the cell behind, moving in `dir` into this one.
    const Cell c = grid.cell(cell);
    const int px = c.x - kDirX[dir];
    const int py = c.y - kDirY[dir];
    if (grid.in_bounds(px, py) && free_space.move_free(grid.index({px, py}), dir))
      dijkstra.relax(grid.index({px, py}) * kDirections + dir, dist, kMove);
  });
}

double GoalHeuristic::operator()(Cell cell, int dir, int level) const {
  const int index = cell.y * width_ + cell.x;
  const double paper = kind_ == Heuristic::h3
                           ? reverse_[static_cast<std::size_t>(index * kDirections + dir)]
                           : manhattan(cell, dir, level);
  return sees_held_ ? std::max(paper, (*run_bound_)(index, dir, level)) : paper;
}

// At rest, heading `dir`, goal at (dx, dy): each axis is one run at best
// (runs are subadditive), plus the fewest quarter turns that face first one
// needed direction and then the other.
double GoalHeuristic::rest_bound(int dx, int dy, int dir) const {
  const StraightRunCosts& c = *runs_;
  const int ax = std::abs(dx);
  const int ay = std::abs(dy);
  if (ax > c.max_cells() || ay > c.max_cells()) return 0.0;
  double turns = 0.0;
  if (dx != 0 && dy != 0) {
    turns =
        std::min(quarter_turns(dir, direction_of(dx, 0)), quarter_turns(dir, direction_of(0, dy))) +
        1;
  } else if (dx != 0 || dy != 0) {
    turns = quarter_turns(dir, direction_of(dx, dy));
  }
  return c.cost(0, ax) + c.cost(0, ay) + turns * turn_s_;
}

double GoalHeuristic::manhattan(Cell cell, int dir, int level) const {
  const int dx = goal_.x - cell.x;
  const int dy = goal_.y - cell.y;
  if (level == 0) return rest_bound(dx, dy, dir);
  // Moving: a first run of m >= 1 cells straight ahead, then a rest path.
  // With the goal p cells ahead and q to the side, m = p is best among
  // m <= p (runs concatenate), and the smallest m > p among overshoots
  // (costs grow with m).
  const StraightRunCosts& c = *runs_;
  const int p = dx * kDirX[dir] + dy * kDirY[dir];
  const int q = std::abs(dx * kDirY[dir] - dy * kDirX[dir]);
  if (std::abs(p) + 1 > c.max_cells() || q > c.max_cells()) return 0.0;
  const double side = q != 0 ? c.cost(0, q) : 0.0;
  double best = kInfinity;
  if (p >= 1) best = c.cost(level, p) + side + (q != 0 ? turn_s_ : 0.0);
  const int m = std::max(p + 1, 1);
  if (m <= c.max_cells())
    best = std::min(best, c.cost(level, m) + c.cost(0, m - p) + side + 2.0 * turn_s_);
  return best;
}

}  // namespace mapfkc::planner
