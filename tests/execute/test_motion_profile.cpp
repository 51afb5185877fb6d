#include <doctest/doctest.h>

#include <cmath>

#include "mapfkc/execute/motion_profile.hpp"

using namespace mapfkc::execute;

namespace {

// Each phase's length matches its speeds (formats.md's plan rule) and the
// phases join up.
void check_consistent(const Profile& p, double s_stop) {
  REQUIRE(p.count > 0);
  for (int i = 0; i < p.count; ++i) {
    const MotionPhase& f = p.phases[static_cast<std::size_t>(i)];
    CHECK(f.s_end - f.s_begin ==
          doctest::Approx((f.v_begin + f.v_end) / 2.0 * (f.t_end - f.t_begin)).epsilon(1e-12));
    if (i > 0) {
      const MotionPhase& e = p.phases[static_cast<std::size_t>(i - 1)];
      CHECK(e.t_end == f.t_begin);
      CHECK(e.s_end == f.s_begin);
      CHECK(e.v_end == f.v_begin);
    }
  }
  CHECK(p.s_end() == s_stop);
  CHECK(p.phases[static_cast<std::size_t>(p.count - 1)].v_end == 0.0);
}

}  // namespace

TEST_CASE("motion profile: rest to rest over one cell, and over ten with a cruise") {
  Profile p = stop_profile(0.0, 0.0, 0.0, 1.0, 2.0, 1.0, 1.0);
  check_consistent(p, 1.0);
  CHECK(p.count == 2);
  CHECK(p.t_end() == doctest::Approx(2.0));
  CHECK(p.phases[0].v_end == doctest::Approx(1.0));
  p = stop_profile(5.0, 3.0, 0.0, 13.0, 2.0, 1.0, 1.0);
  check_consistent(p, 13.0);
  CHECK(p.count == 3);
  CHECK(p.t_end() == doctest::Approx(5.0 + 2.0 + 3.0 + 2.0));
  CHECK(p.time_at_arc(5.0) == doctest::Approx(7.0));
  CHECK(p.phases[1].arc_at(8.5) == doctest::Approx(8.0));
}

TEST_CASE("motion profile: from speed, unequal limits, and the tightest stop") {
  Profile p = stop_profile(0.0, 0.0, 1.0, 0.5, 2.0, 1.0, 1.0);  // v^2 / 2d = 0.5: brake only
  check_consistent(p, 0.5);
  CHECK(p.count == 1);
  CHECK(p.t_end() == doctest::Approx(1.0));
  p = stop_profile(0.0, 0.0, 0.5, 3.0, 1.5, 2.0, 0.5);
  check_consistent(p, 3.0);
  for (int i = 0; i < p.count; ++i) {
    const MotionPhase& f = p.phases[static_cast<std::size_t>(i)];
    const double a = (f.v_end - f.v_begin) / (f.t_end - f.t_begin);
    CHECK(a <= 2.0 + 1e-12);
    CHECK(a >= -0.5 - 1e-12);
    CHECK(f.v_end <= 1.5 + 1e-12);
  }
  CHECK(stop_profile(0.0, 2.0, 0.0, 2.0, 2.0, 1.0, 1.0).count == 0);
}
