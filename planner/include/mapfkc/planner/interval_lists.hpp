// The reservation table's storage: per cell, a sorted list of disjoint time
// intervals and a count of holds (reserved for all time), the lists of all
// cells in one array in cell order, each followed by room to grow. The
// search reads a cell through one 8-byte entry (the entries of a whole map
// fit in the cache where 128-byte per-cell containers did not) and finds
// its intervals beside those of the cells next to it in the row, which a
// move's sweep reads too; an empty cell costs its entry alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mapfkc/planner/time_interval.hpp"

namespace mapfkc::planner {

class IntervalLists {
 public:
  explicit IntervalLists(std::size_t cells);

  std::size_t cells() const { return entries_.size() - 1; }
  /// The cell's intervals, sorted and disjoint; valid until the next insert.
  std::span<const TimeInterval> of(std::size_t cell) const {
    const Entry e = entries_[cell];
    return {data_.data() + e.start, e.count & kCountMask};
  }
  /// Held at least once (the same entry as the intervals: one load for both).
  bool held(std::size_t cell) const { return (entries_[cell].count & kHeldBit) != 0; }

  /// Adds `interval`, merged with every interval it overlaps or touches
  /// (within kTimeEps).
  void insert(std::size_t cell, TimeInterval interval);
  /// Adds `delta` to the cell's holds, which must not go below zero.
  void hold(std::size_t cell, int delta);

  /// A hint that the cell will be read soon: both ends of its list (the
  /// search tests them first) are fetched.
  void prefetch(std::size_t cell) const {
    const Entry e = entries_[cell];
    const std::uint32_t n = e.count & kCountMask;
    if (n == 0) return;
    const TimeInterval* first = data_.data() + e.start;
    __builtin_prefetch(first);
    __builtin_prefetch(first + (n - 1));
  }

 private:
  struct Entry {
    std::uint32_t start;  // in data_; the list's room ends at the next entry's start
    std::uint32_t count;  // the list's length, and kHeldBit
  };
  static constexpr std::uint32_t kHeldBit = 0x80000000u;
  static constexpr std::uint32_t kCountMask = kHeldBit - 1;

  std::size_t count(std::size_t cell) const { return entries_[cell].count & kCountMask; }
  bool has_room(std::size_t cell) const {
    return entries_[cell].start + count(cell) < entries_[cell + 1].start;
  }
  void make_room(std::size_t cell);
  void spread_around(std::size_t cell);
  void share_room(std::size_t first, std::size_t last, std::size_t cell, std::size_t used,
                  std::size_t room);

  std::vector<Entry> entries_;  // one per cell, then one whose start is data_.size()
  std::vector<TimeInterval> data_;
  std::vector<int> holds_;
};

}  // namespace mapfkc::planner
