// Lower bounds on the time of one straight run that ends at rest, per start
// speed level and distance, for the heuristics of Section 4.1: H1 is the
// continuous optimum under v_max, a_max, d_max; H2 the optimum with speeds
// restricted to the levels at cell boundaries (dynamic programming over the
// transition table). Precomputed once per table, up to the longest run.
#pragma once

#include <vector>

#include "mapfkc/planner/speed_transitions.hpp"

namespace mapfkc::planner {

/// The least time to cover `distance_m` from speed v0 and stop, under a speed
/// limit and acceleration/deceleration limits (kInfinity = unlimited);
/// kInfinity if the agent cannot stop within the distance.
double least_stop_time(double v0, double distance_m, double v_max, double a_max, double d_max);

class StraightRunCosts {
 public:
  enum class Kind { continuous, discrete };  // H1, H2
  StraightRunCosts(const SpeedTransitions& transitions, Kind kind, int max_cells);

  /// A lower bound on the time to travel `cells` cells or more straight
  /// ahead from speed level `level` and stop. Non-decreasing in `cells`, and
  /// cost(i, m) + cost(0, n) >= cost(i, m + n), which the heuristics rely on.
  double cost(int level, int cells) const {
    return table_[static_cast<std::size_t>(level) * stride_ + static_cast<std::size_t>(cells)];
  }
  int max_cells() const { return static_cast<int>(stride_) - 1; }

 private:
  std::size_t stride_;
  std::vector<double> table_;  // [level][cells]
};

}  // namespace mapfkc::planner
