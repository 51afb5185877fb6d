#include "mapfkc/execute/motion_profile.hpp"

#include <algorithm>
#include <cmath>

#include "mapfkc/format/motion.hpp"

namespace mapfkc::execute {

double MotionPhase::arc_at(double t) const {
  const double dt = t_end - t_begin;
  if (dt <= 0.0) return s_end;
  const double tau = std::clamp(t - t_begin, 0.0, dt);
  const double a = (v_end - v_begin) / dt;
  return std::min(s_end, s_begin + v_begin * tau + 0.5 * a * tau * tau);
}

double MotionPhase::speed_at(double t) const {
  const double dt = t_end - t_begin;
  if (dt <= 0.0) return v_end;
  const double tau = std::clamp(t - t_begin, 0.0, dt);
  return std::max(0.0, v_begin + (v_end - v_begin) / dt * tau);
}

double MotionPhase::time_at(double s) const {
  const double dt = t_end - t_begin;
  const double ds = std::clamp(s - s_begin, 0.0, s_end - s_begin);
  if (dt <= 0.0 || ds <= 0.0) return t_begin;
  if (ds >= s_end - s_begin) return t_end;
  // The phase's own constant acceleration (its length is its speeds' by
  // construction, so no stretch as segment_piece's), inverted by the plan's law.
  MotionPiece law;
  law.t_begin = t_begin;
  law.t_end = t_end;
  law.dir_x = 1.0;
  law.c1 = v_begin;
  law.c2 = 0.5 * (v_end - v_begin) / dt;
  return law.time_at_arc(ds);
}

const MotionPhase& Profile::at(double t) const {
  for (int i = 0; i + 1 < count; ++i) {
    if (t < phases[static_cast<std::size_t>(i)].t_end) return phases[static_cast<std::size_t>(i)];
  }
  return phases[static_cast<std::size_t>(count - 1)];
}

double Profile::time_at_arc(double s) const {
  for (int i = 0; i < count; ++i) {
    const MotionPhase& p = phases[static_cast<std::size_t>(i)];
    if (s <= p.s_end) return p.time_at(s);
  }
  return t_end();
}

Profile stop_profile(double t, double s, double v, double s_stop, double v_max, double a_max,
                     double d_max) {
  Profile profile;
  const double rem = std::max(0.0, s_stop - s);
  if (rem <= 0.0) return profile;
  v = std::min(v, v_max);
  // The peak speed of accelerate-then-decelerate over rem, capped at v_max.
  double peak = std::sqrt((2.0 * a_max * d_max * rem + d_max * v * v) / (a_max + d_max));
  peak = std::clamp(peak, v, v_max);
  // Accelerating to the peak and braking from it cover rem exactly when the
  // peak is below v_max; only rounding may make them exceed it, by ulps.
  double accel_len = std::max(0.0, (peak * peak - v * v) / (2.0 * a_max));
  double decel_len = peak * peak / (2.0 * d_max);
  if (accel_len + decel_len > rem) {
    if (decel_len >= rem && v > 0.0) {
      accel_len = 0.0;  // at (or rounding above) the speed that stops exactly at s_stop
      peak = v;
      decel_len = rem;
    } else {
      accel_len = rem - decel_len;
    }
  }
  double cruise_len = rem - accel_len - decel_len;
  // A phase too short for the written times to carry (a re-plan just below
  // the peak or just short of the braking point) is folded into its
  // neighbours: no acceleration then, or a gentler braking over the cruise
  // as well. Both stay within the limits: v^2 / (2 rem) <= d_max since the
  // original braking fits in rem.
  auto too_short = [](double length, double v0, double v1) {
    return length > 0.0 && (length < kMinPhaseArc || 2.0 * length / (v0 + v1) < kMinPhaseS);
  };
  if (too_short(accel_len, v, peak) && v > 0.0) {
    peak = v;
    accel_len = 0.0;
    decel_len = std::min(rem, v * v / (2.0 * d_max));
    cruise_len = rem - decel_len;
  }
  if (too_short(cruise_len, peak, peak) && peak > 0.0) {
    decel_len += cruise_len;
    cruise_len = 0.0;
  }
  double now = t;
  double at = s;
  auto add = [&](double length, double v0, double v1, bool last) {
    if (length <= 0.0) return;
    MotionPhase& p = profile.phases[static_cast<std::size_t>(profile.count++)];
    p.t_begin = now;
    p.s_begin = at;
    p.v_begin = v0;
    p.v_end = v1;
    // The duration from the length, so each phase's length is exactly (v0 + v1) / 2 * dt.
    p.t_end = now + 2.0 * length / (v0 + v1);
    // The validator derives the acceleration from the written times; the
    // rounding of t_end must not push it past the limit (at t = 1000 s an
    // ulp is 1e-13 s, which on a phase of 1e-6 s is 1e-7 relative).
    for (int i = 0; i < 8; ++i) {
      const double rate = (v1 - v0) / (p.t_end - now);
      if (rate <= a_max && -rate <= d_max) break;
      p.t_end = std::nextafter(p.t_end, INFINITY);
    }
    p.s_end = last ? s_stop : at + length;
    now = p.t_end;
    at = p.s_end;
  };
  add(accel_len, v, peak, false);
  add(cruise_len, peak, peak, false);
  add(decel_len, peak, 0.0, true);
  return profile;
}

}  // namespace mapfkc::execute
