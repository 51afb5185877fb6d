// Internal helpers for filling report violations the same way everywhere:
// measured numbers rounded to 1e-9 so that reports read well and stay
// byte-stable, and short fixed-precision text for the detail lines.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "mapfkc/format/number_text.hpp"
#include "mapfkc/format/report.hpp"

namespace mapfkc::validator {

/// A measured value as reported: rounded to 1e-9 (beyond double precision
/// for magnitudes of a million and more, which are left as they are).
inline double reported(double value) {
  if (!(std::abs(value) < 1e6)) return value;
  const double r = std::round(value * 1e9) / 1e9;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

inline Point reported(Point p) { return {reported(p.x), reported(p.y)}; }

/// `value` with `digits` decimals, e.g. fixed(1.23456, 3) == "1.235"
/// (fixed_decimals: huge magnitudes in exponent form, no "-0.000").
inline std::string fixed(double value, int digits) { return fixed_decimals(value, digits); }

inline std::string point_text(Point p) { return "(" + fixed(p.x, 2) + ", " + fixed(p.y, 2) + ")"; }

/// A violation of one agent at one state.
inline Violation agent_violation(ViolationType type, int agent_id, int state, double t) {
  Violation v;
  v.type = type;
  v.agents = {agent_id};
  v.state = state;
  v.t = reported(t);
  return v;
}

}  // namespace mapfkc::validator
