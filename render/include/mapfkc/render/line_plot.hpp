// Panels of line plots (x against y, one line per series, horizontal lines
// for constants), drawn with the chart's axes and text: the benchmark's
// plots in the shape of the paper's Fig. 3.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mapfkc::render {

struct PlotSeries {
  std::string label;
  std::vector<std::pair<double, double>> points;  // (x, y), drawn in x order with markers
  std::optional<double> level;                    // instead of points: a dashed line at this y
};

struct PlotPanel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;  // the same index gets the same colour in every panel
};

struct LinePlotOptions {
  int columns = 2;
  int panel_width = 800;   // px
  int panel_height = 440;  // px
};

/// Draws the panels row by row into one PNG; InputError for an unwritable
/// output (and nothing is left at `out_png` then).
void render_line_plots(const std::vector<PlotPanel>& panels, const LinePlotOptions& options,
                       const std::filesystem::path& out_png);

}  // namespace mapfkc::render
