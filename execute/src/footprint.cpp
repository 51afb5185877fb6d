#include "mapfkc/execute/footprint.hpp"

#include <algorithm>
#include <cmath>

namespace mapfkc::execute {

Tiling::Tiling(const Grid& grid, double radius_m)
    : radius_(radius_m),
      per_cell_(radius_m <= 0.5 ? 1 : 2),
      size_(1.0 / per_cell_),
      columns_(grid.width() * per_cell_),
      rows_(grid.height() * per_cell_) {}

void Tiling::covered(Point a, Point b, std::vector<int>& out) const {
  const double x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x);
  const double y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
  const int tx0 = std::max(0, static_cast<int>(std::floor((x0 - radius_ + 0.5) / size_)));
  const int tx1 =
      std::min(columns_ - 1, static_cast<int>(std::floor((x1 + radius_ + 0.5) / size_)));
  const int ty0 = std::max(0, static_cast<int>(std::floor((y0 - radius_ + 0.5) / size_)));
  const int ty1 = std::min(rows_ - 1, static_cast<int>(std::floor((y1 + radius_ + 0.5) / size_)));
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) {
      // Distance from the segment (a box of zero width) to the closed tile.
      const double dx = std::max({0.0, lo_x(tx) - x1, x0 - (lo_x(tx) + size_)});
      const double dy = std::max({0.0, lo_y(ty) - y1, y0 - (lo_y(ty) + size_)});
      if (dx * dx + dy * dy < radius_ * radius_) out.push_back(ty * columns_ + tx);
    }
  }
}

std::pair<double, double> Tiling::cover_span(Point a, Point b, int tile) const {
  const int tx = tile % columns_;
  const int ty = tile / columns_;
  const bool along_x = a.y == b.y;
  // The coordinates along and across the move, and the tile's extents in them.
  const double a0 = along_x ? a.x : a.y;
  const double a1 = along_x ? b.x : b.y;
  const double across = along_x ? a.y : a.x;
  const double lo = along_x ? lo_x(tx) : lo_y(ty);
  const double lo_across = along_x ? lo_y(ty) : lo_x(tx);
  const double gap = std::max({0.0, lo_across - across, across - (lo_across + size_)});
  const double w = std::sqrt(std::max(0.0, radius_ * radius_ - gap * gap));
  // Covered while the along coordinate is in (lo - w, lo + size + w).
  const double length = std::abs(a1 - a0);
  if (length == 0.0) return {0.0, 1.0};
  const double sign = a1 > a0 ? 1.0 : -1.0;
  double u_in = sign > 0 ? (lo - w - a0) / length : (a0 - (lo + size_ + w)) / length;
  double u_out = sign > 0 ? (lo + size_ + w - a0) / length : (a0 - (lo - w)) / length;
  return {std::clamp(u_in, 0.0, 1.0), std::clamp(u_out, 0.0, 1.0)};
}

}  // namespace mapfkc::execute
