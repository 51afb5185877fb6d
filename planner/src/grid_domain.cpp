#include "mapfkc/planner/grid_domain.hpp"

#include <algorithm>
#include <cassert>

#include "mapfkc/planner/direction.hpp"

namespace mapfkc::planner {
namespace {

// Intersection of two sorted lists of closed intervals; intervals that miss
// each other by less than kTimeEps meet in a point.
void intersect(const std::vector<TimeInterval>& a, const std::vector<TimeInterval>& b,
               std::vector<TimeInterval>& out) {
  out.clear();
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    const double lo = std::max(a[i].begin, b[j].begin);
    const double hi = std::min(a[i].end, b[j].end);
    if (lo <= hi + kTimeEps) out.push_back({lo, std::max(lo, hi)});
    if (a[i].end < b[j].end) {
      ++i;
    } else {
      ++j;
    }
  }
}

}  // namespace

GridDomain::GridDomain(const Grid& grid, const FreeSpace& free_space, const SpeedTransitions& table,
                       const TransitionSweeps& sweeps, const ReservationTable& reservations,
                       double turn_time_s)
    : grid_(grid),
      free_(free_space),
      table_(table),
      reservations_(reservations),
      turn_s_(turn_time_s),
      levels_(table.level_count()) {
  const std::size_t count = table.all().size();
  sweeps_.resize(count * kDirs);
  for (std::size_t t = 0; t < count; ++t) {
    for (int d = 0; d < kDirs; ++d) {
      const int rx = -kDirY[d];  // right-hand side of the move
      const int ry = kDirX[d];
      for (const SweptCell& s : sweeps.of(static_cast<int>(t))) {
        sweeps_[t * kDirs + static_cast<std::size_t>(d)].push_back(
            WorldSweep{s.cell.along * kDirX[d] + s.cell.side * rx,
                       s.cell.along * kDirY[d] + s.cell.side * ry, s.t_begin, s.t_end});
      }
    }
  }
}

void GridDomain::set_agent(Cell start, int start_dir, Cell goal, const GoalHeuristic& heuristic) {
  start_ = start;
  start_dir_ = start_dir;
  goal_ = goal;
  goal_cell_ = grid_.index(goal);
  heuristic_ = &heuristic;
}

std::size_t GridDomain::state_count() const {
  return static_cast<std::size_t>(grid_.cell_count()) * kDirs * static_cast<std::size_t>(levels_);
}

bool GridDomain::start(Successor& out) const {
  const int cell = grid_.index(start_);
  if (!free_.rest_free(cell) || reservations_.rest_held(cell)) return false;
  const TimeInterval safe = safe_interval_at(reservations_.rest_reserved(cell), 0.0);
  if (safe.begin > safe.end) return false;
  out.node = SearchNode{0.0, safe.end, safe.end, 0.0, -1, state_id(cell, start_dir_, 0), 0, true};
  out.h = (*heuristic_)(start_, start_dir_, 0);
  return true;
}

bool GridDomain::is_goal(const SearchNode& node) const {
  return node.can_wait && node.limit == kInfinity && cell_of(node.state) == goal_cell_;
}

void GridDomain::successors(const SearchNode& node, std::vector<Successor>& out) {
  const int cell = cell_of(node.state);
  const int dir = dir_of(node.state);
  const int level = level_of(node.state);
  if (node.can_wait) {
    const Cell c = grid_.cell(cell);
    for (int d = 0; d < kDirs; ++d) {
      if (free_.move_free(cell, d))
        reservations_.prefetch(grid_.index({c.x + kDirX[d], c.y + kDirY[d]}));
    }
    // Turn first (at rest, in the same safe interval), then wait, then go.
    for (int d = 0; d < kDirs; ++d) {
      if (!free_.move_free(cell, d)) continue;
      const double turn = quarter_turns(dir, d) * turn_s_;
      const double lo = node.lo + turn;
      const double hi = std::min(node.hi + turn, node.limit);
      if (lo > hi) continue;
      for (const Transition& t : table_.from(0))
        expand_move(cell, d, table_.index_of(t), lo, hi, out);
    }
    return;
  }
  if (!free_.move_free(cell, dir)) return;
  for (const Transition& t : table_.from(level))
    expand_move(cell, dir, table_.index_of(t), node.lo, node.hi, out);
}

void GridDomain::feasible_departures(int cell, int dir, int transition, double lo, double hi) {
  pieces_.clear();
  pieces_.push_back({lo, hi});
  const int x0 = cell % grid_.width();
  const int y0 = cell / grid_.width();
  for (const WorldSweep& s :
       sweeps_[static_cast<std::size_t>(transition) * kDirs + static_cast<std::size_t>(dir)]) {
    const int x = x0 + s.dx;
    const int y = y0 + s.dy;
    if (!grid_.in_bounds(x, y)) continue;  // nobody is ever there
    const int c = y * grid_.width() + x;
    if (reservations_.held(c)) {
      pieces_.clear();
      return;
    }
    const auto reserved = reservations_.reserved(c);
    if (reserved.empty()) continue;
    // Gap k is [reserved[k-1].end, reserved[k].begin]; departing at tau
    // keeps (tau + t_begin, tau + t_end) inside it iff
    // tau in [gap begin - t_begin, gap end - t_end]. The bounds stay exact
    // (touching is exactly touching); kTimeEps only forgives rounding.
    const double p_lo = pieces_.front().begin;
    const double p_hi = pieces_.back().end;
    auto k = static_cast<std::size_t>(
        std::lower_bound(reserved.begin(), reserved.end(), p_lo + s.t_end - kTimeEps,
                         [](const TimeInterval& r, double t) { return r.begin < t; }) -
        reserved.begin());
    allowed_.clear();
    for (; k <= reserved.size(); ++k) {
      const double gap_begin = k == 0 ? -kInfinity : reserved[k - 1].end;
      if (gap_begin == kInfinity) break;  // reserved for good
      const double gap_end = k == reserved.size() ? kInfinity : reserved[k].begin;
      const double a = gap_begin - s.t_begin;
      if (a > p_hi + kTimeEps) break;
      const double b = gap_end - s.t_end;
      if (a <= b + kTimeEps) allowed_.push_back({a, std::max(a, b)});
    }
    intersect(pieces_, allowed_, merged_);
    std::swap(pieces_, merged_);
    if (pieces_.empty()) return;
  }
}

void GridDomain::expand_move(int cell, int dir, int transition, double lo, double hi,
                             std::vector<Successor>& out) {
  const Cell from = grid_.cell(cell);
  const Cell to{from.x + kDirX[dir], from.y + kDirY[dir]};
  const int target = grid_.index(to);
  const Transition& t = table_.all()[static_cast<std::size_t>(transition)];
  if (t.to == 0 && (!free_.rest_free(target) || reservations_.rest_held(target))) return;
  feasible_departures(cell, dir, transition, lo, hi);
  if (pieces_.empty()) return;
  const double h = (*heuristic_)(to, dir, t.to);
  const std::uint32_t state = state_id(target, dir, t.to);
  const auto action = static_cast<std::uint32_t>(transition);
  if (t.to != 0) {
    for (const TimeInterval& p : pieces_) {
      const double a = p.begin + t.duration_s;
      const double b = p.end + t.duration_s;
      out.push_back(Successor{SearchNode{a, b, b, t.duration_s, -1, state, action, false}, h});
    }
    return;
  }
  // Arriving at rest: the earliest arrival in each safe interval at the target.
  const auto rest = reservations_.rest_reserved(target);
  for (const TimeInterval& p : pieces_) {
    const double a = p.begin + t.duration_s;
    const double b = p.end + t.duration_s;
    auto k = static_cast<std::size_t>(
        std::lower_bound(rest.begin(), rest.end(), a - kTimeEps,
                         [](const TimeInterval& r, double time) { return r.begin < time; }) -
        rest.begin());
    for (; k <= rest.size(); ++k) {
      const double gap_begin = k == 0 ? -kInfinity : rest[k - 1].end;
      const double gap_end = k == rest.size() ? kInfinity : rest[k].begin;
      if (gap_begin > b + kTimeEps || gap_begin == kInfinity) break;
      const double g = std::clamp(gap_begin, a, b);
      if (gap_end < g - kTimeEps) continue;
      out.push_back(
          Successor{SearchNode{g, gap_end, gap_end, t.duration_s, -1, state, action, true}, h});
    }
  }
}

Trajectory GridDomain::trajectory(const std::vector<PathStep>& path) const {
  Trajectory tr;
  tr.start = start_;
  tr.start_dir = start_dir_;
  for (std::size_t k = 1; k < path.size(); ++k) {
    tr.moves.push_back(TrajectoryMove{grid_.cell(cell_of(path[k - 1].state)), dir_of(path[k].state),
                                      static_cast<int>(path[k].action), path[k - 1].departure_s});
  }
  normalize_times(tr, table_, turn_s_);
  return tr;
}

}  // namespace mapfkc::planner
