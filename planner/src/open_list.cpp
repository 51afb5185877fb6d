#include "mapfkc/planner/open_list.hpp"

#include <algorithm>
#include <cassert>

namespace mapfkc::planner {

void OpenList::clear() {
  heap_.clear();
  position_.clear();
  hole_ = false;
}

void OpenList::fill_hole() {
  if (!hole_) return;
  hole_ = false;
  const Entry last = heap_.back();
  heap_.pop_back();
  sift_down(0, last);  // the hole held a place, so some entry is left
}

[[gnu::always_inline]] inline void OpenList::place(std::size_t i, const Entry& e) {
  heap_[i] = e;
  position_[static_cast<std::size_t>(e.node)] = static_cast<std::int32_t>(i);
}

// The sifts are inlined: an Entry passed on the stack is written in halves
// and read whole, which stalls the load (store forwarding fails).
[[gnu::always_inline]] inline void OpenList::sift_up(std::size_t i, Entry e) {
  while (i > 0) {
    const std::size_t parent = (i - 1) / 4;
    if (!before(e, heap_[parent])) break;
    place(i, heap_[parent]);
    i = parent;
  }
  place(i, e);
}

[[gnu::always_inline]] inline void OpenList::sift_down(std::size_t i, Entry e) {
  const std::size_t n = heap_.size();
  for (;;) {
    const std::size_t child = 4 * i + 1;
    if (child >= n) break;
    std::size_t best = child;
    if (child + 4 <= n) {  // all four children: a tournament of selects, no jumps
      const std::size_t left = child + static_cast<std::size_t>(before(heap_[child + 1], heap_[child]));
      const std::size_t right =
          child + 2 + static_cast<std::size_t>(before(heap_[child + 3], heap_[child + 2]));
      best = before(heap_[right], heap_[left]) ? right : left;
    } else {
      for (std::size_t c = child + 1; c < n; ++c) {
        if (before(heap_[c], heap_[best])) best = c;
      }
    }
    if (!before(heap_[best], e)) break;
    place(i, heap_[best]);
    i = best;
  }
  place(i, e);
}

void OpenList::push(std::int32_t node, double f, double g) {
  if (position_.size() <= static_cast<std::size_t>(node))
    position_.resize(static_cast<std::size_t>(node) + 1, -1);
  assert(position_[static_cast<std::size_t>(node)] < 0);
  if (hole_) {
    hole_ = false;
    sift_down(0, entry(node, f, g));
    return;
  }
  heap_.push_back(entry(node, f, g));
  sift_up(heap_.size() - 1, entry(node, f, g));
}

void OpenList::update(std::int32_t node, double f, double g) {
  fill_hole();
  const std::int32_t at = position_[static_cast<std::size_t>(node)];
  assert(at >= 0);
  const Entry e = entry(node, f, g);
  const auto i = static_cast<std::size_t>(at);
  if (i > 0 && before(e, heap_[(i - 1) / 4])) {
    sift_up(i, e);
  } else {
    sift_down(i, e);
  }
}

void OpenList::remove(std::int32_t node) {
  fill_hole();
  const std::int32_t at = position_[static_cast<std::size_t>(node)];
  assert(at >= 0);
  position_[static_cast<std::size_t>(node)] = -1;
  const Entry last = heap_.back();
  heap_.pop_back();
  const auto i = static_cast<std::size_t>(at);
  if (i == heap_.size()) return;  // it was the last
  if (i > 0 && before(last, heap_[(i - 1) / 4])) {
    sift_up(i, last);
  } else {
    sift_down(i, last);
  }
}

std::int32_t OpenList::pop() {
  fill_hole();
  assert(!heap_.empty());
  const std::int32_t top = heap_.front().node;
  position_[static_cast<std::size_t>(top)] = -1;
  if (heap_.size() == 1) {
    heap_.pop_back();
  } else {
    hole_ = true;
  }
  return top;
}

}  // namespace mapfkc::planner
