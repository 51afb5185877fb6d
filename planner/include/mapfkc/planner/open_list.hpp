// The OPEN list of the SIPP loop (Algorithm 1): an indexed 4-ary min-heap
// of node indices by f, with the keys of nodes changed in place (A*'s
// "update x in OPEN") and nodes removed, so that nothing stale lingers.
// pop() leaves the root empty and the next push fills it: A* with a
// consistent heuristic keeps f along a straight run, so that push is often
// the new least node, placed with one look at the root's children, not
// the pop's sift of the last entry to the bottom and the push's back up.
// The order is total, so the pops are those of a plain heap.
#pragma once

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

}  // namespace mapfkc::planner
