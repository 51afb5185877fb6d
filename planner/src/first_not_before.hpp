// std::lower_bound without the data-dependent branch: the hot searches of
// the loop (reservations of a swept cell, windows of a state) run over short
// sorted lists that are rarely in cache, where a mispredicted branch per
// probe costs more than the compare. Same result as std::lower_bound.
#pragma once

#include <cstddef>
#include <span>

namespace mapfkc::planner {

/// The index of the first element e of `list` with !before(e, key).
template <typename T, typename Key, typename Before>
std::size_t first_not_before(std::span<const T> list, const Key& key, Before before) {
  std::size_t n = list.size();
  if (n == 0) return 0;
  const T* base = list.data();
  while (n > 1) {
    const std::size_t half = n / 2;
    base = before(base[half], key) ? base + half : base;  // a cmov, not a jump
    n -= half;
  }
  return static_cast<std::size_t>(base - list.data()) + (before(*base, key) ? 1 : 0);
}

/// The same, galloping back from the end first: for keys usually near it
/// (a state's windows, where A* reaches later times later), the probes stay
/// in the list's last, recently written cache lines.
template <typename T, typename Key, typename Before>
std::size_t first_not_before_near_end(std::span<const T> list, const Key& key, Before before) {
  const std::size_t n = list.size();
  if (n == 0 || before(list[n - 1], key)) return n;
  std::size_t hi = n - 1;  // !before(list[hi], key): the answer is at most hi
  std::size_t step = 1;
  while (hi >= step && !before(list[hi - step], key)) {
    hi -= step;
    step *= 2;
  }
  const std::size_t lo = hi >= step ? hi - step : 0;  // before(list[lo], key) unless lo is 0
  return lo + first_not_before(list.subspan(lo, hi - lo), key, before);
}

}  // namespace mapfkc::planner
