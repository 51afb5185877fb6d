// What a picture drawn of a plan shows, for whoever places it beside other
// things (the review page): its size, and where in it each violation episode
// sits. Drawing fills these in; the page reads them, and neither needs the other.
#pragma once

#include <cstddef>
#include <vector>

#include "mapfkc/format/violation_type.hpp"

namespace mapfkc {

/// The occupancy heatmap's picture and the top of its colour bar.
struct HeatmapInfo {
  int width = 0, height = 0;  // of the picture, px
  double max_seconds = 0;     // the top of the colour bar: the busiest cell's seconds
};

/// One thumbnail of the violation sheet: the episode it shows and where it sits.
struct SheetTile {
  ViolationType type;
  std::vector<int> agents;       // ids involved, ascending
  double t;                      // the episode's first time, s (the frame shown)
  std::size_t violation;         // index into report.violations of the episode's first violation
  int left, top, width, height;  // px in the sheet
};

struct SheetInfo {
  int width = 0, height = 0;  // of the sheet, px
  std::vector<SheetTile> tiles;
  std::size_t more = 0;  // episodes not shown
};

}  // namespace mapfkc
