// The four headings of the grid (formats.md, "World conventions"): 0 = east
// (+x), 1 = south (+y), 2 = west, 3 = north; heading degrees are 90 times that.
#pragma once

#include <cstdlib>

namespace mapfkc::planner {

inline constexpr int kDirections = 4;
inline constexpr int kDirX[kDirections] = {1, 0, -1, 0};
inline constexpr int kDirY[kDirections] = {0, 1, 0, -1};

/// The number of 90 degree turns from one heading to another (0, 1 or 2).
inline int quarter_turns(int from, int to) {
  const int d = std::abs(from - to) % kDirections;
  return d == 3 ? 1 : d;
}

inline double heading_degrees(int dir) { return 90.0 * dir; }

/// The direction of a heading in degrees (0, 90, 180 or 270); -1 otherwise.
inline int direction_of_degrees(double degrees) {
  for (int d = 0; d < kDirections; ++d) {
    if (degrees == heading_degrees(d)) return d;
  }
  return -1;
}

}  // namespace mapfkc::planner
