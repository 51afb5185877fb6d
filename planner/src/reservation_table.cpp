#include "mapfkc/planner/reservation_table.hpp"

#include <algorithm>

namespace mapfkc::planner {

ReservationTable::ReservationTable(int width, int height, double reach_m)
    : width_(width),
      height_(height),
      reach_m_(reach_m),
      footprint_(rest_footprint(reach_m)),
      trivial_footprint_(footprint_.size() == 1),
      sweep_(static_cast<std::size_t>(width) * height),
      rest_(trivial_footprint_ ? 0 : static_cast<std::size_t>(width) * height),
      pass_(trivial_footprint_ ? 0 : static_cast<std::size_t>(width) * height) {}

void ReservationTable::reserve(int cell, TimeInterval interval) {
  if (!(interval.begin < interval.end)) return;
  sweep_.insert(index(cell), interval);
}

void ReservationTable::reserve_rest(int cell, TimeInterval interval) {
  if (!(interval.begin < interval.end)) return;
  const int x = cell % width_;
  const int y = cell / width_;
  for (const CellOffset& f : footprint_) {
    if (in_map(x + f.along, y + f.side))
      sweep_.insert(index((y + f.side) * width_ + x + f.along), interval);
  }
  if (!trivial_footprint_) rest_.insert(index(cell), interval);
}

void ReservationTable::reserve_pass(int cell, TimeInterval interval) {
  if (!(interval.begin < interval.end) || trivial_footprint_) return;
  pass_.insert(index(cell), interval);
}

void ReservationTable::hold_endpoint(int cell, int delta) {
  const int x = cell % width_;
  const int y = cell / width_;
  for (const CellOffset& f : footprint_) {
    const int sx = x + f.along;
    const int sy = y + f.side;
    if (in_map(sx, sy)) sweep_.hold(index(sy * width_ + sx), delta);
  }
  if (!trivial_footprint_) rest_.hold(index(cell), delta);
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
