// Division by a number fixed at run time (a grid's width, a table's level
// count) as a multiply and a shift, the way compilers divide by a
// constant: decoding a state id otherwise costs a hardware division, whose
// latency sat on the path to every node the search opens.
#pragma once

#include <bit>
#include <cassert>
#include <cstdint>

namespace mapfkc::planner {

class Divider {
 public:
  /// `divisor` >= 1.
  explicit Divider(std::uint32_t divisor)
      : shift_(31 + (divisor > 1 ? std::bit_width(divisor - 1) : 0)),
        multiplier_(((std::uint64_t{1} << shift_) + divisor - 1) / divisor) {
    assert(divisor >= 1);
  }

  /// n / divisor, exact for every n below 2^31: with m = ceil(2^(31 + l) / d),
  /// l = ceil(log2 d), the error of n * m / 2^(31 + l) stays below 1/d
  /// (Granlund and Montgomery), and n * m < 2^64.
  std::uint32_t operator()(std::uint32_t n) const {
    assert(n < (std::uint32_t{1} << 31));
    return static_cast<std::uint32_t>((n * multiplier_) >> shift_);
  }

 private:
  int shift_;
  std::uint64_t multiplier_;
};

}  // namespace mapfkc::planner
