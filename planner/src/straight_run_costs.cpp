#include "mapfkc/planner/straight_run_costs.hpp"

#include <algorithm>
#include <cmath>

#include "mapfkc/planner/time_interval.hpp"

namespace mapfkc::planner {

double least_stop_time(double v0, double distance_m, double v_max, double a_max, double d_max) {
  const double ia = std::isinf(a_max) ? 0.0 : 1.0 / a_max;  // 1/a, 0 when unlimited
  const double id = std::isinf(d_max) ? 0.0 : 1.0 / d_max;
  if (distance_m <= 0.0) return v0 == 0.0 ? 0.0 : kInfinity;
  if (v0 * v0 * id / 2.0 > distance_m * (1.0 + 1e-12)) return kInfinity;  // cannot stop in time
  // Accelerate to a peak u, then decelerate: (u^2 - v0^2)/2a + u^2/2d = L.
  double u = v_max;
  if (ia + id > 0.0)
    u = std::min(v_max, std::sqrt((distance_m + v0 * v0 * ia / 2.0) / ((ia + id) / 2.0)));
  u = std::max(u, v0);
  const double accel_m = (u * u - v0 * v0) * ia / 2.0;
  const double decel_m = u * u * id / 2.0;
  const double cruise_m = std::max(0.0, distance_m - accel_m - decel_m);
  return (u - v0) * ia + u * id + cruise_m / u;
}

StraightRunCosts::StraightRunCosts(const SpeedTransitions& transitions, Kind kind, int max_cells)
    : stride_(static_cast<std::size_t>(max_cells) + 1) {
  const int levels = transitions.level_count();
  table_.assign(static_cast<std::size_t>(levels) * stride_, kInfinity);
  auto at = [this](int level, int cells) -> double& {
    return table_[static_cast<std::size_t>(level) * stride_ + static_cast<std::size_t>(cells)];
  };
  if (kind == Kind::continuous) {
    for (int i = 0; i < levels; ++i) {
      for (int m = 0; m <= max_cells; ++m) {
        at(i, m) = least_stop_time(transitions.speeds()[i], m * kCellM, transitions.top_speed(),
                                   transitions.a_max(), transitions.d_max());
      }
    }
  } else {
    // E[m][i] = min_j dur(i -> j) + E[m - 1][j], E[0][0] = 0.
    at(0, 0) = 0.0;
    for (int m = 1; m <= max_cells; ++m) {
      for (int i = 0; i < levels; ++i) {
        double best = kInfinity;
        for (const Transition& t : transitions.from(i))
          best = std::min(best, t.duration_s + at(t.to, m - 1));
        at(i, m) = best;
      }
    }
  }
  // "m cells or more": the suffix minimum makes the bound monotone and keeps
  // it a lower bound (cost of an exact run of m >= the minimum over m' >= m).
  for (int i = 0; i < levels; ++i) {
    for (int m = max_cells - 1; m >= 0; --m) at(i, m) = std::min(at(i, m), at(i, m + 1));
  }
}

}  // namespace mapfkc::planner
