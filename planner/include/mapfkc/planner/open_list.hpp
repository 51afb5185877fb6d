// The OPEN list of the SIPP loop (Algorithm 1): an indexed 4-ary min-heap
// of node indices by f, with the keys of nodes changed in place (A*'s
// "update x in OPEN") and nodes removed, so that nothing stale lingers.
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
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }

  /// Least f first; among equal f the larger g (deeper); then the smaller
  /// node index, so that the order is total and searches reproducible.
  void push(std::int32_t node, double f, double g);
  /// Gives a node in the list a new key.
  void update(std::int32_t node, double f, double g);
  void remove(std::int32_t node);
  std::int32_t pop();
  /// The node pop() returns next.
  std::int32_t top() const { return heap_.front().node; }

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
  static bool before(const Entry& a, const Entry& b) {
    if (a.f != b.f) return a.f < b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.node < b.node;
  }
  void place(std::size_t i, const Entry& e);
  void sift_up(std::size_t i, Entry e);
  void sift_down(std::size_t i, Entry e);

  std::vector<Entry> heap_;
  std::vector<std::int32_t> position_;  // per node; -1 when not in the heap
};

}  // namespace mapfkc::planner
