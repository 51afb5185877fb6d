// Time intervals of the reservation table and the search: a cell is swept
// during an open interval (Section 2.2, sweeping intervals), so intervals
// that only touch do not conflict.
#pragma once

#include <limits>

namespace mapfkc::planner {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Slack for comparing computed times (s): intervals that overlap by less than
/// this are treated as touching. It is far below the validator's tolerance.
inline constexpr double kTimeEps = 1e-9;

struct TimeInterval {
  double begin = 0.0;  // s
  double end = 0.0;    // s, may be kInfinity
  friend bool operator==(const TimeInterval&, const TimeInterval&) = default;
};

}  // namespace mapfkc::planner
