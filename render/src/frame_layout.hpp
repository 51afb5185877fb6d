// Where things go in a video frame: the map scaled to fit above a status
// bar with its aspect kept, and the world-to-pixel transform (formats.md,
// "World conventions": cell (x, y) centred at point (x, y), row 0 on top).
#pragma once

#include "mapfkc/format/grid.hpp"

namespace mapfkc::render {

/// Pixel coordinates are continuous: pixel (i, j) covers [i, i+1] × [j, j+1],
/// x to the right, y down, as OpenCV's images are stored.
struct FrameLayout {
  int width = 0;          // frame, px
  int height = 0;         // frame, px
  double scale = 1.0;     // px per metre (= per cell)
  double map_left = 0.0;  // px of the map's left edge (world x = -0.5)
  double map_top = 0.0;   // px of the map's top edge (world y = -0.5)
  int bar_top = 0;        // first row of the status bar
  int bar_height = 0;     // rows

  double px(double x_m) const { return map_left + (x_m + 0.5) * scale; }
  double py(double y_m) const { return map_top + (y_m + 0.5) * scale; }
};

/// Fits a `grid` into a `width` × `height` frame, leaving the status bar at
/// the bottom and a small margin around the map.
FrameLayout layout_frame(const Grid& grid, int width, int height);

}  // namespace mapfkc::render
