// Real polynomials of degree at most 4 on a closed interval, with exact
// (non-sampling) root isolation: the derivative's roots are bracketed
// recursively, so the polynomial is monotone between consecutive brackets, and
// each sign change is then located by safeguarded Newton-bisection. The
// squared distance of two agents on constant-acceleration segments is such a
// polynomial (formats.md, "Feasibility": no collision at any real time).
#pragma once

#include <array>
#include <cassert>

namespace mapfkc::validator {

/// A list of at most N values held in place (no allocation in the hot loop).
template <class T, int N>
class FixedList {
 public:
  void push_back(const T& value) {
    assert(size_ < N);
    items_[static_cast<std::size_t>(size_++)] = value;
  }
  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T& operator[](int i) const { return items_[static_cast<std::size_t>(i)]; }
  T& operator[](int i) { return items_[static_cast<std::size_t>(i)]; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + size_; }

 private:
  std::array<T, N> items_{};
  int size_ = 0;
};

/// c[0] + c[1] x + … + c[4] x^4.
struct Polynomial {
  static constexpr int kMaxDegree = 4;
  std::array<double, kMaxDegree + 1> c{};

  double operator()(double x) const;
  Polynomial derivative() const;
  /// The index of the highest non-zero coefficient; 0 for constants.
  int degree() const;
  /// The polynomial q(u) = p(x0 + u), a Taylor shift.
  Polynomial shifted(double x0) const;

  friend Polynomial operator+(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator-(const Polynomial& a, const Polynomial& b);
  /// Asserts that the product's degree is at most kMaxDegree.
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
};

struct Interval {
  double begin = 0.0;
  double end = 0.0;
};

struct Extremum {
  double x = 0.0;
  double value = 0.0;
};

/// Interior points of (lo, hi), increasing, at which p' changes sign: p is
/// monotone between consecutive points of {lo, breakpoints…, hi}.
FixedList<double, Polynomial::kMaxDegree> monotone_breakpoints(const Polynomial& p, double lo,
                                                               double hi);

/// The point of [a, b] where "p(x) < 0" flips, for p monotone on [a, b] with
/// (p(a) < 0) != (p(b) < 0); to within a few ulps of the bracket.
double sign_change(const Polynomial& p, double a, double b);

/// The smallest value of p on [lo, hi] and the first x where it is taken.
Extremum minimum(const Polynomial& p, double lo, double hi);

/// The maximal sub-intervals of [lo, hi] on which p < 0 (their closures),
/// increasing; at most three for degree 4.
FixedList<Interval, 3> negative_intervals(const Polynomial& p, double lo, double hi);

/// A quick conservative test: true only if p >= 0 everywhere on [lo, hi]
/// (all Bernstein coefficients on the interval are non-negative). False
/// means "maybe negative somewhere"; use minimum() to decide.
bool certainly_nonnegative(const Polynomial& p, double lo, double hi);

}  // namespace mapfkc::validator
