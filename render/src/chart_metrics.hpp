// The sizes of a chart's parts — text, lines, ticks — all derived from the
// image size, so that a chart reads the same at any resolution.
#pragma once

#include <algorithm>
#include <cmath>

#include "chart_axes.hpp"
#include "text_drawing.hpp"

namespace mapfkc::render {

struct ChartMetrics {
  double text_px = 12;  // digit height of titles and axis names
  int line_px = 2;      // data lines
  TextStyle text;       // titles and axis names
  TextStyle small;      // tick labels, legend, limit names
  AxesStyle axes;
};

inline ChartMetrics chart_metrics(int width, int height) {
  ChartMetrics m;
  m.text_px = std::clamp(std::min(height / 48.0, width / 80.0), 7.0, 40.0);
  m.line_px = std::max(2, static_cast<int>(std::lround(m.text_px / 7.0)));
  m.text = text_style(m.text_px);
  m.small = text_style(m.text_px * 0.85);
  m.axes.text = m.small;
  m.axes.line_px = std::max(1, m.line_px / 2);
  m.axes.tick_px = static_cast<int>(std::lround(m.text_px * 0.4));
  return m;
}

}  // namespace mapfkc::render
