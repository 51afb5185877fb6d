#include "mapfkc/planner/sweep.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace mapfkc::planner {

double time_at_distance(std::span<const Phase> phases, double s_m) {
  assert(!phases.empty());
  for (const Phase& p : phases) {
    if (s_m > p.s_end && &p != &phases.back()) continue;
    const double ds = std::clamp(s_m - p.s_begin, 0.0, p.s_end - p.s_begin);
    const double duration = p.t_end - p.t_begin;
    if (duration <= 0.0 || ds <= 0.0) return p.t_begin;
    const double a = (p.v_end - p.v_begin) / duration;
    // v0 t + a t^2 / 2 = ds, in the form that is stable for a -> 0 and a < 0.
    const double root = std::sqrt(std::max(0.0, p.v_begin * p.v_begin + 2.0 * a * ds));
    const double t = 2.0 * ds / (p.v_begin + root);
    return p.t_begin + std::min(t, duration);
  }
  return phases.back().t_end;
}

std::vector<SweptCell> sweep_move(std::span<const Phase> phases, double reach_m) {
  assert(!phases.empty());
  const double length = phases.back().s_end;
  const int k = static_cast<int>(std::ceil(reach_m));
  std::vector<SweptCell> cells;
  for (int along = -k; along <= k + 1; ++along) {
    for (int side = -k; side <= k; ++side) {
      // Centre at distance < reach from the point s on the segment iff
      // |s - along| < w with w = sqrt(reach^2 - side^2).
      const double h2 = reach_m * reach_m - static_cast<double>(side) * side;
      if (h2 <= 0.0) continue;
      const double w = std::sqrt(h2);
      const double s_lo = std::max(0.0, along - w);
      const double s_hi = std::min(length, along + w);
      if (!(s_lo < s_hi)) continue;
      cells.push_back(
          SweptCell{{along, side}, time_at_distance(phases, s_lo), time_at_distance(phases, s_hi)});
    }
  }
  return cells;
}

TransitionSweeps::TransitionSweeps(const SpeedTransitions& table, double reach_m) {
  for (const Transition& t : table.all()) sweeps_.push_back(sweep_move(t.phases, reach_m));
}

std::vector<CellOffset> rest_footprint(double reach_m) {
  const int k = static_cast<int>(std::ceil(reach_m));
  std::vector<CellOffset> cells;
  for (int along = -k; along <= k; ++along) {
    for (int side = -k; side <= k; ++side) {
      if (static_cast<double>(along) * along + static_cast<double>(side) * side <
          reach_m * reach_m) {
        cells.push_back({along, side});
      }
    }
  }
  return cells;
}

}  // namespace mapfkc::planner
