#include "mapfkc/planner/reservation_table.hpp"

#include <algorithm>
#include <cassert>

namespace mapfkc::planner {

ReservationTable::ReservationTable(int width, int height, double reach_m)
    : width_(width),
      height_(height),
      footprint_(rest_footprint(reach_m)),
      trivial_footprint_(footprint_.size() == 1),
      sweep_(static_cast<std::size_t>(width) * height) {
  if (!trivial_footprint_) rest_.resize(sweep_.size());
}

void ReservationTable::insert(std::vector<TimeInterval>& list, TimeInterval interval) {
  // First interval that ends at or after the new one begins (touching merges).
  auto first = std::lower_bound(list.begin(), list.end(), interval.begin - kTimeEps,
                                [](const TimeInterval& r, double t) { return r.end < t; });
  auto last = first;
  while (last != list.end() && last->begin <= interval.end + kTimeEps) {
    interval.begin = std::min(interval.begin, last->begin);
    interval.end = std::max(interval.end, last->end);
    ++last;
  }
  if (first == last) {
    list.insert(first, interval);
  } else {
    *first = interval;
    list.erase(first + 1, last);
  }
}

// Edited as a vector (`many`, whose capacity stays), kept inline when few.
void ReservationTable::insert(CellReservations& cell, TimeInterval interval) {
  if (cell.count <= kInline) cell.many.assign(cell.few, cell.few + cell.count);
  insert(cell.many, interval);
  cell.count = static_cast<std::uint32_t>(cell.many.size());
  if (cell.count <= kInline) std::copy(cell.many.begin(), cell.many.end(), cell.few);
}

void ReservationTable::reserve(int cell, TimeInterval interval) {
  if (!(interval.begin < interval.end)) return;
  insert(sweep_[static_cast<std::size_t>(cell)], interval);
  if (trivial_footprint_) return;
  const int x = cell % width_;
  const int y = cell / width_;
  for (const CellOffset& f : footprint_) {
    if (in_map(x + f.along, y + f.side)) {
      insert(rest_[static_cast<std::size_t>((y + f.side) * width_ + x + f.along)], interval);
    }
  }
}

void ReservationTable::hold_endpoint(int cell, int delta) {
  const int x = cell % width_;
  const int y = cell / width_;
  for (const CellOffset& f : footprint_) {
    const int sx = x + f.along;
    const int sy = y + f.side;
    if (!in_map(sx, sy)) continue;
    int& held = sweep_[static_cast<std::size_t>(sy * width_ + sx)].held;
    held += delta;
    assert(held >= 0);
    if (trivial_footprint_) continue;
    for (const CellOffset& g : footprint_) {
      if (in_map(sx + g.along, sy + g.side)) {
        rest_[static_cast<std::size_t>((sy + g.side) * width_ + sx + g.along)].held += delta;
      }
    }
  }
}

TimeInterval safe_interval_at(std::span<const TimeInterval> reserved, double t) {
  // First reservation ending after t; the gap before it holds t unless it has begun.
  auto it = std::upper_bound(reserved.begin(), reserved.end(), t,
                             [](double time, const TimeInterval& r) { return time < r.end; });
  const double begin = it == reserved.begin() ? -kInfinity : std::prev(it)->end;
  const double end = it == reserved.end() ? kInfinity : it->begin;
  if (it != reserved.end() && it->begin < t) return {1.0, 0.0};
  return {begin, end};
}

}  // namespace mapfkc::planner
