#include "frame_layout.hpp"

#include <algorithm>
#include <cmath>

namespace mapfkc::render {

FrameLayout layout_frame(const Grid& grid, int width, int height) {
  FrameLayout layout;
  layout.width = width;
  layout.height = height;
  layout.bar_height = std::clamp(static_cast<int>(std::lround(height * 0.06)), 14, 44);
  layout.bar_height = std::min(layout.bar_height, height / 3);
  layout.bar_top = height - layout.bar_height;
  const double margin = std::max(2.0, std::min(width, layout.bar_top) * 0.02);
  const double area_w = std::max(1.0, width - 2 * margin);
  const double area_h = std::max(1.0, layout.bar_top - 2 * margin);
  const double cols = std::max(1, grid.width());
  const double rows = std::max(1, grid.height());
  layout.scale = std::min(area_w / cols, area_h / rows);
  layout.map_left = (width - cols * layout.scale) / 2;
  layout.map_top = (layout.bar_top - rows * layout.scale) / 2;
  return layout;
}

}  // namespace mapfkc::render
