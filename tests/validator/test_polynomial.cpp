#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "mapfkc/validator/polynomial.hpp"

using mapfkc::validator::certainly_nonnegative;
using mapfkc::validator::minimum;
using mapfkc::validator::monotone_breakpoints;
using mapfkc::validator::negative_intervals;
using mapfkc::validator::Polynomial;
using mapfkc::validator::sign_change;

namespace {

Polynomial from_roots(std::initializer_list<double> roots, double scale = 1.0) {
  Polynomial p;
  p.c[0] = scale;
  for (double r : roots) {
    Polynomial factor;
    factor.c[0] = -r;
    factor.c[1] = 1.0;
    p = p * factor;
  }
  return p;
}

}  // namespace

TEST_CASE("validator polynomial: evaluation, derivative, degree and shift") {
  Polynomial p;
  p.c = {1.0, -2.0, 0.5, 0.0, 3.0};
  CHECK(p(0.0) == 1.0);
  CHECK(p(2.0) == doctest::Approx(1.0 - 4.0 + 2.0 + 48.0));
  CHECK(p.degree() == 4);
  const Polynomial d = p.derivative();
  CHECK(d.c[0] == -2.0);
  CHECK(d.c[1] == 1.0);
  CHECK(d.c[3] == 12.0);
  CHECK(d.degree() == 3);
  CHECK(Polynomial{}.degree() == 0);
  const Polynomial q = p.shifted(1.5);
  for (double u : {-2.0, -0.3, 0.0, 0.7, 4.0}) CHECK(q(u) == doctest::Approx(p(1.5 + u)));
}

TEST_CASE("validator polynomial: sign changes and breakpoints of a quartic with four roots") {
  const Polynomial p = from_roots({1.0, 2.0, 3.0, 4.0});
  const auto breakpoints = monotone_breakpoints(p, 0.0, 5.0);
  REQUIRE(breakpoints.size() == 3);
  // p' has roots at 2.5 and 2.5 ± sqrt(5)/2.
  CHECK(breakpoints[0] == doctest::Approx(2.5 - std::sqrt(5.0) / 2.0).epsilon(1e-12));
  CHECK(breakpoints[1] == doctest::Approx(2.5).epsilon(1e-12));
  CHECK(breakpoints[2] == doctest::Approx(2.5 + std::sqrt(5.0) / 2.0).epsilon(1e-12));
  CHECK(sign_change(p, 0.0, breakpoints[0]) == doctest::Approx(1.0).epsilon(1e-14));

  const auto negative = negative_intervals(p, 0.0, 5.0);
  REQUIRE(negative.size() == 2);
  CHECK(negative[0].begin == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(negative[0].end == doctest::Approx(2.0).epsilon(1e-14));
  CHECK(negative[1].begin == doctest::Approx(3.0).epsilon(1e-14));
  CHECK(negative[1].end == doctest::Approx(4.0).epsilon(1e-14));

  const auto flipped = negative_intervals(Polynomial{} - p, 0.0, 5.0);
  REQUIRE(flipped.size() == 3);
  CHECK(flipped[0].begin == 0.0);
  CHECK(flipped[2].end == 5.0);
}

TEST_CASE("validator polynomial: a double root touches zero without going below") {
  const Polynomial touching = from_roots({1.5, 1.5});
  CHECK(negative_intervals(touching, 0.0, 3.0).empty());
  const auto m = minimum(touching, 0.0, 3.0);
  CHECK(m.x == doctest::Approx(1.5).epsilon(1e-12));
  CHECK(m.value == doctest::Approx(0.0).epsilon(1e-20));
  // Just below zero is found, however shallow.
  Polynomial dipping = touching;
  dipping.c[0] -= 1e-10;
  const auto dip = negative_intervals(dipping, 0.0, 3.0);
  REQUIRE(dip.size() == 1);
  CHECK(dip[0].begin == doctest::Approx(1.5 - 1e-5).epsilon(1e-9));
  CHECK(dip[0].end == doctest::Approx(1.5 + 1e-5).epsilon(1e-9));
}

TEST_CASE("validator polynomial: constant, linear and degenerate intervals") {
  Polynomial constant;
  constant.c[0] = -1.0;
  auto all = negative_intervals(constant, 2.0, 7.0);
  REQUIRE(all.size() == 1);
  CHECK(all[0].begin == 2.0);
  CHECK(all[0].end == 7.0);
  Polynomial line;
  line.c = {-3.0, 1.0, 0.0, 0.0, 0.0};
  auto below = negative_intervals(line, 0.0, 10.0);
  REQUIRE(below.size() == 1);
  CHECK(below[0].end == doctest::Approx(3.0));
  auto point = negative_intervals(constant, 4.0, 4.0);
  REQUIRE(point.size() == 1);
  CHECK(point[0].begin == 4.0);
  CHECK(point[0].end == 4.0);
}

TEST_CASE(
    "validator polynomial: the Bernstein bound never claims a negative polynomial is "
    "non-negative") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0);
  int proven = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Polynomial p;
    for (double& c : p.c) c = coefficient(rng);
    p.c[0] += 3.0;
    const bool bound = certainly_nonnegative(p, 0.0, 1.0);
    const bool negative = !negative_intervals(p, 0.0, 1.0).empty();
    if (bound) {
      ++proven;
      CHECK_FALSE(negative);
    }
  }
  CHECK(proven > 100);  // and it does prove many
  // A square is non-negative; its Bernstein form on a small enough interval shows it.
  CHECK(certainly_nonnegative(from_roots({5.0, 5.0}), 0.0, 1.0));
}

TEST_CASE("validator polynomial: the negative set agrees with dense sampling on random quartics") {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> root(-1.0, 11.0);
  std::uniform_real_distribution<double> scale(-3.0, 3.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Polynomial p = from_roots({root(rng), root(rng), root(rng), root(rng)}, scale(rng));
    const auto intervals = negative_intervals(p, 0.0, 10.0);
    const auto m = minimum(p, 0.0, 10.0);
    double sampled_min = p(0.0);
    int missed = 0;
    constexpr int kSamples = 20000;
    for (int i = 0; i <= kSamples; ++i) {
      const double x = 10.0 * i / kSamples;
      const bool inside = std::any_of(intervals.begin(), intervals.end(), [&](const auto& iv) {
        return x >= iv.begin - 1e-9 && x <= iv.end + 1e-9;
      });
      if (p(x) < -1e-9 && !inside) ++missed;
      sampled_min = std::min(sampled_min, p(x));
    }
    CHECK(missed == 0);
    CHECK(m.value <= sampled_min + 1e-9);
    CHECK(m.value >= sampled_min - 1e-3 * std::max(1.0, std::abs(sampled_min)));
  }
}
