#include "mapfkc/validator/polynomial.hpp"

#include <algorithm>
#include <cmath>

namespace mapfkc::validator {

double Polynomial::operator()(double x) const {
  double value = c[kMaxDegree];
  for (int i = kMaxDegree - 1; i >= 0; --i) value = value * x + c[static_cast<std::size_t>(i)];
  return value;
}

Polynomial Polynomial::derivative() const {
  Polynomial d;
  for (std::size_t i = 1; i <= kMaxDegree; ++i) d.c[i - 1] = static_cast<double>(i) * c[i];
  return d;
}

int Polynomial::degree() const {
  for (int i = kMaxDegree; i > 0; --i) {
    if (c[static_cast<std::size_t>(i)] != 0.0) return i;
  }
  return 0;
}

Polynomial Polynomial::shifted(double x0) const {
  // Repeated synthetic division by (x - x0) yields the Taylor coefficients.
  Polynomial q = *this;
  for (std::size_t k = 0; k < kMaxDegree; ++k) {
    for (std::size_t i = kMaxDegree - 1; i + 1 > k; --i) q.c[i] += x0 * q.c[i + 1];
  }
  return q;
}

Polynomial operator+(const Polynomial& a, const Polynomial& b) {
  Polynomial s;
  for (std::size_t i = 0; i <= Polynomial::kMaxDegree; ++i) s.c[i] = a.c[i] + b.c[i];
  return s;
}

Polynomial operator-(const Polynomial& a, const Polynomial& b) {
  Polynomial s;
  for (std::size_t i = 0; i <= Polynomial::kMaxDegree; ++i) s.c[i] = a.c[i] - b.c[i];
  return s;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  assert(a.degree() + b.degree() <= Polynomial::kMaxDegree);
  Polynomial p;
  const auto da = static_cast<std::size_t>(a.degree());
  const auto db = static_cast<std::size_t>(b.degree());
  for (std::size_t i = 0; i <= da; ++i) {
    for (std::size_t j = 0; j <= db && i + j <= Polynomial::kMaxDegree; ++j) {
      p.c[i + j] += a.c[i] * b.c[j];
    }
  }
  return p;
}

namespace {

// A bracket narrower than this (relative to the magnitude of its ends) is a root.
constexpr double kRelativeWidth = 4e-16;
constexpr int kMaxIterations = 200;

double bracket_tolerance(double a, double b) {
  return kRelativeWidth * std::max({1.0, std::abs(a), std::abs(b)});
}

}  // namespace

double sign_change(const Polynomial& p, double a, double b) {
  // Safeguarded Newton ("rtsafe"): a Newton step when it stays inside the
  // bracket and shrinks it fast enough, a bisection otherwise.
  const Polynomial dp = p.derivative();
  const bool negative_at_a = p(a) < 0.0;
  double step_before = b - a;
  double step = step_before;
  double x = a + 0.5 * (b - a);
  double fx = p(x);
  double slope = dp(x);
  for (int i = 0; i < kMaxIterations; ++i) {
    if (fx == 0.0) return x;
    if ((fx < 0.0) == negative_at_a) {
      a = x;
    } else {
      b = x;
    }
    if (b - a <= bracket_tolerance(a, b)) break;
    const bool newton_outside = ((x - b) * slope - fx) * ((x - a) * slope - fx) > 0.0;
    const bool newton_slow = std::abs(2.0 * fx) > std::abs(step_before * slope);
    step_before = step;
    if (newton_outside || newton_slow) {
      step = 0.5 * (b - a);
      x = a + step;
    } else {
      step = fx / slope;
      x -= step;
      if (!(x > a && x < b)) {
        step = 0.5 * (b - a);
        x = a + step;
      }
    }
    if (std::abs(step) <= bracket_tolerance(a, b)) return x;
    fx = p(x);
    slope = dp(x);
  }
  return a + 0.5 * (b - a);
}

FixedList<double, Polynomial::kMaxDegree> monotone_breakpoints(const Polynomial& p, double lo,
                                                               double hi) {
  FixedList<double, Polynomial::kMaxDegree> breakpoints;
  if (p.degree() <= 1 || !(hi > lo)) return breakpoints;
  const Polynomial d = p.derivative();
  // p' is monotone between its own breakpoints, so it changes sign at most
  // once on each of those pieces.
  const auto inner = monotone_breakpoints(d, lo, hi);
  double a = lo;
  bool negative_at_a = d(lo) < 0.0;
  for (int i = 0; i <= inner.size(); ++i) {
    const double b = i < inner.size() ? inner[i] : hi;
    const bool negative_at_b = d(b) < 0.0;
    if (negative_at_a != negative_at_b) {
      double x = sign_change(d, a, b);
      if (!breakpoints.empty()) x = std::max(x, breakpoints[breakpoints.size() - 1]);
      breakpoints.push_back(x);
    }
    a = b;
    negative_at_a = negative_at_b;
  }
  return breakpoints;
}

Extremum minimum(const Polynomial& p, double lo, double hi) {
  Extremum best{lo, p(lo)};
  auto consider = [&](double x) {
    const double v = p(x);
    if (v < best.value) best = {x, v};
  };
  for (double x : monotone_breakpoints(p, lo, hi)) consider(x);
  consider(hi);
  return best;
}

FixedList<Interval, 3> negative_intervals(const Polynomial& p, double lo, double hi) {
  FixedList<Interval, 3> intervals;
  const auto breakpoints = monotone_breakpoints(p, lo, hi);
  double a = lo;
  bool inside = p(lo) < 0.0;
  double begin = lo;
  for (int i = 0; i <= breakpoints.size(); ++i) {
    const double b = i < breakpoints.size() ? breakpoints[i] : hi;
    const bool inside_at_b = p(b) < 0.0;
    if (inside_at_b != inside) {
      const double x = sign_change(p, a, b);
      if (inside) {
        intervals.push_back({begin, x});
      } else {
        begin = x;
      }
      inside = inside_at_b;
    }
    a = b;
  }
  if (inside) intervals.push_back({begin, hi});
  return intervals;
}

bool certainly_nonnegative(const Polynomial& p, double lo, double hi) {
  // q(u) = p(lo + w u) on [0, 1]; its Bernstein coefficients of degree 4
  // bound it from below.
  Polynomial q = p.shifted(lo);
  const double w = hi - lo;
  double power = 1.0;
  for (double& coefficient : q.c) {
    coefficient *= power;
    power *= w;
  }
  const auto& g = q.c;
  const double b0 = g[0];
  const double b1 = g[0] + g[1] / 4.0;
  const double b2 = g[0] + g[1] / 2.0 + g[2] / 6.0;
  const double b3 = g[0] + 0.75 * g[1] + 0.5 * g[2] + 0.25 * g[3];
  const double b4 = g[0] + g[1] + g[2] + g[3] + g[4];
  return b0 >= 0.0 && b1 >= 0.0 && b2 >= 0.0 && b3 >= 0.0 && b4 >= 0.0;
}

}  // namespace mapfkc::validator
