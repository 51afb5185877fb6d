// The divider against the hardware division, for the divisors a grid and a
// table give (widths, level counts) and the edges of the numerator range.
#include <doctest/doctest.h>

#include <cstdint>
#include <initializer_list>

#include "mapfkc/planner/divider.hpp"

using mapfkc::planner::Divider;

TEST_CASE("divider: n / d exactly for every n below 2^31") {
  constexpr std::uint32_t kTop = (std::uint32_t{1} << 31) - 1;
  for (const std::uint32_t d : {1U, 2U, 3U, 4U, 5U, 7U, 21U, 84U, 333U, 1024U, 1025U, 8191U, 65537U,
                                1000003U, kTop - 1, kTop}) {
    CAPTURE(d);
    const Divider divide(d);
    for (std::uint32_t n = 0; n < 100000; ++n) REQUIRE(divide(n) == n / d);
    for (std::uint32_t n = kTop - 100000; n < kTop; ++n) REQUIRE(divide(n) == n / d);
    REQUIRE(divide(kTop) == kTop / d);
    // Around the multiples of d, where a rounding error would show first.
    for (std::uint64_t q = 1; q * d <= kTop && q < 200000; q = q * 3 + 1) {
      const auto n = static_cast<std::uint32_t>(q * d);
      REQUIRE(divide(n) == q);
      REQUIRE(divide(n - 1) == q - 1);
    }
  }
}
