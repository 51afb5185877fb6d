#include "mapfkc/planner/interval_lists.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <stdexcept>

namespace mapfkc::planner {

namespace {

// How many lists make_room looks past for one with room to spare before
// the block around shares its room out again (spread_around): a list
// filling up borrows from a neighbour, which moves the lists between by
// one place.
constexpr std::size_t kReach = 64;
// A block of lists shares its room out again while that room is a
// kSlackShare-th of its lists and intervals; the array grows by half its
// intervals and a place per list.
constexpr std::size_t kSlackShare = 4;

std::uint32_t checked_index(std::size_t index) {
  if (index > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("the reservation table holds more than 2^32 intervals");
  return static_cast<std::uint32_t>(index);
}

}  // namespace

IntervalLists::IntervalLists(std::size_t cells)
    : entries_(cells + 1, Entry{0, 0}), holds_(cells, 0) {}

void IntervalLists::insert(std::size_t cell, TimeInterval interval) {
  const std::size_t n = count(cell);
  TimeInterval* list = data_.data() + entries_[cell].start;
  // First interval that ends at or after the new one begins (touching merges).
  TimeInterval* first = std::lower_bound(list, list + n, interval.begin - kTimeEps,
                                         [](const TimeInterval& r, double t) { return r.end < t; });
  TimeInterval* last = first;
  while (last != list + n && last->begin <= interval.end + kTimeEps) {
    interval.begin = std::min(interval.begin, last->begin);
    interval.end = std::max(interval.end, last->end);
    ++last;
  }
  if (first != last) {  // merged into one: the list keeps its length or shrinks
    *first = interval;
    std::copy(last, list + n, first + 1);
    entries_[cell].count -= static_cast<std::uint32_t>(last - first - 1);
    return;
  }
  const std::size_t at = static_cast<std::size_t>(first - list);
  if (!has_room(cell)) {
    make_room(cell);
    assert(has_room(cell));
    list = data_.data() + entries_[cell].start;
  }
  std::copy_backward(list + at, list + n, list + n + 1);
  list[at] = interval;
  ++entries_[cell].count;
}

void IntervalLists::hold(std::size_t cell, int delta) {
  int& holds = holds_[cell];
  holds += delta;
  assert(holds >= 0);
  entries_[cell].count = (entries_[cell].count & kCountMask) | (holds > 0 ? kHeldBit : 0);
}

// One free place after the cell's list: taken from the nearest list after
// it with room, the lists between moved up by one; past the last list the
// array grows. None near: the lists around share their room out again.
void IntervalLists::make_room(std::size_t cell) {
  const std::size_t cells = this->cells();
  const std::size_t stop = std::min(cells, cell + 1 + kReach);
  std::size_t lender = cell + 1;
  while (lender < stop && !has_room(lender)) ++lender;
  if (lender == cells) {
    data_.emplace_back();
    entries_[cells].start = checked_index(data_.size());
    lender = cells - 1;
    if (lender == cell) return;
  } else if (lender == stop) {
    spread_around(cell);
    return;
  }
  const auto from = data_.begin() + entries_[cell + 1].start;
  const auto to =
      data_.begin() + entries_[lender].start + static_cast<std::ptrdiff_t>(count(lender));
  std::copy_backward(from, to, to + 1);
  for (std::size_t k = cell + 1; k <= lender; ++k) ++entries_[k].start;
}

// The lists of the smallest aligned block around the cell with room
// enough share it out again, by their lengths (and one place more for the
// cell). Only when the whole array is short of room does it grow: sharing
// the whole array whenever one busy stretch filled cost the time of the
// whole map per stretch (a second on a 1000x1000 map for 300 000 inserts).
void IntervalLists::spread_around(std::size_t cell) {
  const std::size_t cells = this->cells();
  std::size_t used = 0;
  for (std::size_t block = 2 * kReach;; block *= 2) {
    const std::size_t first = block >= cells ? 0 : cell / block * block;
    const std::size_t last = std::min(cells, first + block);
    used = 0;
    for (std::size_t c = first; c < last; ++c) used += count(c);
    const std::size_t room = entries_[last].start - entries_[first].start - used;
    if (room > 0 && room * kSlackShare >= (last - first) + used) {
      share_room(first, last, cell, used, room);
      return;
    }
    if (block >= cells) break;
  }
  // The array grows by room for half of each list's length again, and one
  // place more per list (so an empty cell's first interval needs no move).
  // `used` is the whole array's: the loop's last block was all of it.
  std::size_t room = 0;
  for (std::size_t c = 0; c < cells; ++c) room += count(c) / 2 + 1;
  const std::uint32_t size = checked_index(used + room);
  data_.reserve(size);  // exactly: no doubling on top of the growth
  data_.resize(size);
  entries_[cells].start = size;
  share_room(0, cells, cell, used, room);
}

// The block [first, last)'s room, one place to `cell` and the rest by
// each list's length and one.
void IntervalLists::share_room(std::size_t first, std::size_t last, std::size_t cell,
                               std::size_t used, std::size_t room) {
  const std::size_t base = entries_[first].start;
  // A copy of the block's lists, freed on return: a share of the whole
  // array would otherwise keep an array's worth allocated.
  const std::vector<TimeInterval> lists(
      data_.begin() + static_cast<std::ptrdiff_t>(base),
      data_.begin() + static_cast<std::ptrdiff_t>(entries_[last - 1].start + count(last - 1)));
  const std::size_t shared = room - 1;
  const std::size_t weight = (last - first) + used;
  std::size_t at = base;
  std::size_t seen = 0;
  for (std::size_t c = first; c < last; ++c) {
    const std::size_t n = count(c);
    const auto from = lists.begin() + static_cast<std::ptrdiff_t>(entries_[c].start - base);
    std::copy(from, from + static_cast<std::ptrdiff_t>(n),
              data_.begin() + static_cast<std::ptrdiff_t>(at));
    entries_[c].start = static_cast<std::uint32_t>(at);
    seen += n;
    const std::size_t weight_seen = seen + (c - first + 1);
    at = base + seen + (c >= cell ? 1 : 0) + shared * weight_seen / weight;
  }
  assert(at == entries_[last].start);
}

}  // namespace mapfkc::planner
