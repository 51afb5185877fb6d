// Axes of a chart panel: "nice" tick steps (1, 2 or 5 × 10^k), grid lines,
// the frame, ticks and their labels, and dashed limit lines.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "colour_map.hpp"
#include "mapfkc/render/chart.hpp"
#include "text_drawing.hpp"

namespace mapfkc::render {

struct Ticks {
  double step = 1.0;
  int decimals = 0;            // for the labels
  std::vector<double> values;  // within [lo, hi]
};

/// About `target` ticks over [lo, hi] (lo < hi).
Ticks nice_ticks(double lo, double hi, int target);

/// The label of a tick value with `decimals` decimals ("-0" written "0").
std::string tick_label(double value, int decimals);

struct AxesStyle {
  TextStyle text;   // tick labels
  int line_px = 1;  // frame and ticks
  int tick_px = 5;  // tick length, outwards
};

/// Light grid lines at the ticks (drawn first, under the data).
void draw_grid_lines(cv::Mat& image, const ChartPanel& panel, const Ticks& time,
                     const Ticks& value);

/// The panel's frame, ticks on the left and bottom, value labels on the left,
/// and time labels below when `time_labels` (drawn last, over the data).
void draw_axes(cv::Mat& image, const ChartPanel& panel, const Ticks& time, const Ticks& value,
               bool time_labels, const AxesStyle& style);

/// A dashed horizontal line across the panel at `value` (drawn under the data).
void draw_limit_line(cv::Mat& image, const ChartPanel& panel, double value, int line_px);

/// The name of a limit line at its right end, on a white patch (drawn over
/// the data so that it stays readable).
void draw_limit_label(cv::Mat& image, const ChartPanel& panel, double value,
                      const std::string& label, const TextStyle& text, int line_px);

}  // namespace mapfkc::render
