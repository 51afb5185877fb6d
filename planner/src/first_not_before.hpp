// std::lower_bound without the data-dependent branch: the hot searches of
// the loop (reservations of a swept cell, windows of a state) run over short
// sorted lists that are rarely in cache, where a mispredicted branch per
// probe costs more than the compare. Same result as std::lower_bound.
// Forced inline: GCC kept the galloping search out of line in the push's
// search of a state's windows, a call for every push, whose cost was the
// call's more than the search's (docs/performance-history.md, tenth pass).
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>

namespace mapfkc::planner {

/// The index of the first element e of `list` with !before(e, key).
template <typename T, typename Key, typename Before>
[[gnu::always_inline]] inline std::size_t first_not_before(std::span<const T> list, const Key& key,
                                                           Before before) {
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

/// The same, galloping from `start` (a guess of the answer) toward it: a
/// few probes near the guess instead of a search over the whole list.
template <typename T, typename Key, typename Before>
[[gnu::always_inline]] inline std::size_t first_not_before_from(std::span<const T> list,
                                                                const Key& key, Before before,
                                                                std::size_t start) {
  const std::size_t n = list.size();
  std::size_t at = std::min(start, n);
  std::size_t step = 1;
  if (at < n && before(list[at], key)) {  // the answer is after `at`
    while (at + step < n && before(list[at + step], key)) {
      at += step;
      step *= 2;
    }
    const std::size_t end = std::min(at + step, n);  // the answer is in (at, end]
    return at + 1 + first_not_before(list.subspan(at + 1, end - (at + 1)), key, before);
  }
  while (at >= step && !before(list[at - step], key)) {  // the answer is at most `at`
    at -= step;
    step *= 2;
  }
  const std::size_t lo = at >= step ? at - step : 0;  // before(list[lo], key) unless lo is 0
  return lo + first_not_before(list.subspan(lo, at - lo), key, before);
}

}  // namespace mapfkc::planner
