// The 4-connected grid of 1 m cells shared by every component (formats.md,
// "World conventions"): cell (x, y) is column x, row y, row 0 at the top.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mapfkc {

struct Cell {
  int x = 0;  // column
  int y = 0;  // row
  friend bool operator==(const Cell&, const Cell&) = default;
};

/// A point in metres; the centre of cell (x, y) is the point (x, y).
struct Point {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point&, const Point&) = default;
};

/// An occupancy grid. Rows keep the map's own characters so that writing a
/// map back gives the bytes that were read.
class Grid {
 public:
  Grid() = default;
  /// rows.size() must be height and every row width characters long.
  explicit Grid(std::vector<std::string> rows);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::string>& rows() const { return rows_; }

  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool in_bounds(Cell c) const { return in_bounds(c.x, c.y); }
  /// False outside the map.
  bool passable(int x, int y) const {
    return in_bounds(x, y) && passable_[static_cast<std::size_t>(y) * width_ + x] != 0;
  }
  bool passable(Cell c) const { return passable(c.x, c.y); }
  /// Row-major index of an in-bounds cell.
  int index(Cell c) const { return c.y * width_ + c.x; }
  Cell cell(int index) const { return {index % width_, index / width_}; }
  int cell_count() const { return width_ * height_; }

  /// MovingAI's passable characters: '.', 'G', 'S', 'E'.
  static bool passable_char(char c) { return c == '.' || c == 'G' || c == 'S' || c == 'E'; }

  friend bool operator==(const Grid& a, const Grid& b) { return a.rows_ == b.rows_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::string> rows_;
  std::vector<std::uint8_t> passable_;
};

}  // namespace mapfkc
