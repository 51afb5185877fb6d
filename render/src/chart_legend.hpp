// The legend beside a chart: which agents the lines are (and, when they were
// chosen by default, how many of how many), and the violation marker.
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "chart_metrics.hpp"
#include "colour_map.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::render {

struct Legend {
  std::vector<std::string> header;   // lines above the entries
  std::vector<std::string> entries;  // one per line colour (the last may count the rest)
  bool violations = false;           // add a "violation" entry
  int width = 0;                     // px
};

/// The legend of the agents `chosen` (plan indices) in line order.
Legend make_legend(const Plan& plan, const std::vector<std::size_t>& chosen, bool defaulted,
                   bool violations, const ChartMetrics& m);

/// Draws the legend with its top left corner at (left, top).
void draw_legend(cv::Mat& image, const Legend& legend, const std::vector<Rgb>& colours, int left,
                 int top, const ChartMetrics& m);

}  // namespace mapfkc::render
