// The executor's motion along a straight run: the fastest way from the
// current arc position and speed to rest at a given arc, under a_max,
// v_max and d_max (accelerate, cruise, decelerate). Closed forms only;
// the phases' ends are the states the executor writes.
#pragma once

#include <array>

namespace mapfkc::execute {

/// No phase of a profile is shorter than these (m of arc, s) unless the
/// whole move is: shorter ones cannot be told from rests by the validator's
/// tolerance, nor their accelerations read exactly from the written times.
inline constexpr double kMinPhaseArc = 1e-5;
inline constexpr double kMinPhaseS = 1e-6;

/// Constant acceleration from (t_begin, s_begin, v_begin) to (t_end, s_end, v_end).
struct MotionPhase {
  double t_begin = 0, t_end = 0;  // s
  double s_begin = 0, s_end = 0;  // arc, m
  double v_begin = 0, v_end = 0;  // m/s

  double arc_at(double t) const;
  double speed_at(double t) const;
  /// The time at which the phase reaches arc s (s_begin <= s <= s_end).
  double time_at(double s) const;
};

struct Profile {
  std::array<MotionPhase, 3> phases;
  int count = 0;
  double t_end() const { return count ? phases[static_cast<std::size_t>(count - 1)].t_end : 0.0; }
  double s_end() const { return count ? phases[static_cast<std::size_t>(count - 1)].s_end : 0.0; }
  /// The phase holding time t (the last one after its end).
  const MotionPhase& at(double t) const;
  /// The first time the profile reaches arc s (its end time past its end).
  double time_at_arc(double s) const;
};

/// From (t, s, v) to rest at s_stop, as fast as the limits allow. Needs
/// v^2 / (2 d_max) <= s_stop - s (the executor always leaves room to stop).
Profile stop_profile(double t, double s, double v, double s_stop, double v_max, double a_max,
                     double d_max);

}  // namespace mapfkc::execute
