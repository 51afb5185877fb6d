// The agent model of formats.md ("Agent model"): a disk with speed,
// acceleration and turning limits. a_max or d_max absent means unlimited.
#pragma once

#include <optional>

namespace mapfkc {

struct Model {
  double radius_m = 0.5;
  double v_max = 2.0;                 // m/s
  std::optional<double> a_max = 1.0;  // m/s^2; nullopt = unlimited
  std::optional<double> d_max = 1.0;  // m/s^2, positive; nullopt = unlimited
  double turn_time_s = 1.0;           // seconds per 90 degrees in place
  friend bool operator==(const Model&, const Model&) = default;
};

/// Headings are degrees in [0, 360): 0 east (+x), 90 south (+y), 180 west, 270 north.
inline constexpr int kHeadingEast = 0;
inline constexpr int kHeadingSouth = 90;
inline constexpr int kHeadingWest = 180;
inline constexpr int kHeadingNorth = 270;

}  // namespace mapfkc
