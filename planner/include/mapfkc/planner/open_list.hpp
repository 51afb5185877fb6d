// The OPEN list of the SIPP loop (Algorithm 1): an indexed 4-ary min-heap
// of node indices by f, with the keys of nodes changed in place (A*'s
// "update x in OPEN") and nodes removed, so that nothing stale lingers.
// pop() leaves the root empty and the next push fills it: A* with a
// consistent heuristic keeps f along a straight run, so that push is often
// the new least node, placed with one look at the root's children, not
// the pop's sift of the last entry to the bottom and the push's back up.
// The order is total, so the pops are those of a plain heap.
// Defined here, not in a .cpp: the search calls it a few times for every
// node it expands, and inlined into the loop it is a tenth faster.
#pragma once

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mapfkc::planner {

class OpenList {
 public:
  void clear();
  bool empty() const { return heap_.size() == (hole_ ? 1 : 0); }
  std::size_t size() const { return heap_.size() - (hole_ ? 1 : 0); }

  /// Least f first; among equal f the larger g (deeper); then the smaller
  /// node index, so that the order is total and searches reproducible.
  void push(std::int32_t node, double f, double g);
  /// Gives a node in the list a new key.
  void update(std::int32_t node, double f, double g);
  void remove(std::int32_t node);
  std::int32_t pop();
  /// Whether the node is in the list (pushed, not popped or removed).
  bool contains(std::int32_t node) const {
    const auto i = static_cast<std::size_t>(node);
    return i < position_.size() && position_[i] >= 0;
  }
  /// The node pop() returns next.
  std::int32_t top() {
    fill_hole();
    return heap_.front().node;
  }

 private:
  // f and g as integers that order as the doubles do (g reversed: larger
  // first), so that a comparison is two integer compares, not four
  // floating-point ones with their unordered cases.
  struct Entry {
    std::uint64_t f, g;
    std::int32_t node;
  };
  // The bits of a double, flipped so that unsigned order is numeric order
  // (negatives reversed below the positives); -0 is first made +0, as the
  // doubles compare them equal. Keys are never NaN (Sipp::push drops those).
  static std::uint64_t ordered(double x) {
    assert(!std::isnan(x));
    const auto bits = std::bit_cast<std::uint64_t>(x + 0.0);
    return bits >> 63 ? ~bits : bits | (std::uint64_t{1} << 63);
  }
  static Entry entry(std::int32_t node, double f, double g) {
    return Entry{ordered(f), ~ordered(g), node};
  }
  // Without branches: which of two heap entries comes first is as good as
  // random to the branch predictor, and a mispredicted jump per compare
  // was a third of the search's mispredictions.
  static bool before(const Entry& a, const Entry& b) {
    const bool by_node = a.node < b.node;
    const bool by_g = (a.g < b.g) | ((a.g == b.g) & by_node);
    return (a.f < b.f) | ((a.f == b.f) & by_g);
  }
  void fill_hole();  // what pop() left undone, when no push came to do it
  void place(std::size_t i, const Entry& e);
  void sift_up(std::size_t i, Entry e);
  void sift_down(std::size_t i, Entry e);

  std::vector<Entry> heap_;
  std::vector<std::int32_t> position_;  // per node; -1 when not in the heap
  bool hole_ = false;                   // heap_[0] is empty (popped)
};

inline void OpenList::clear() {
  heap_.clear();
  position_.clear();
  hole_ = false;
}

inline void OpenList::fill_hole() {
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
      const std::size_t left =
          child + static_cast<std::size_t>(before(heap_[child + 1], heap_[child]));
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

inline void OpenList::push(std::int32_t node, double f, double g) {
  if (position_.size() <= static_cast<std::size_t>(node))  // nodes come numbered 0, 1, 2, ...
    position_.resize(std::max(static_cast<std::size_t>(node) + 1, 2 * position_.size()), -1);
  assert(position_[static_cast<std::size_t>(node)] < 0);
  if (hole_) {
    hole_ = false;
    sift_down(0, entry(node, f, g));
    return;
  }
  heap_.push_back(entry(node, f, g));
  sift_up(heap_.size() - 1, entry(node, f, g));
}

inline void OpenList::update(std::int32_t node, double f, double g) {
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

inline void OpenList::remove(std::int32_t node) {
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

inline std::int32_t OpenList::pop() {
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
