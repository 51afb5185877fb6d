// The colour legend at the right end of a frame's bar: "0 [ramp] high", the
// ramp one-pixel columns coloured at their centres' fraction of its width.
// The replay frames' status bar (speed) and the heatmap's colour bar
// (seconds) draw it.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "colour_map.hpp"
#include "frame_layout.hpp"
#include "text_drawing.hpp"

namespace mapfkc::render {

/// Where the legend's parts go, left to right (x in pixels).
struct BarLegend {
  std::string low = "0";
  std::string high;
  int gap = 0;  // between a text and the ramp
  int low_x = 0;
  int ramp_left = 0;
  int ramp_right = 0;
  int high_x = 0;
};

/// The legend ending `pad` before the bar's right end, its ramp
/// `ramp_width` wide, `high` at its top end.
BarLegend bar_legend(const FrameLayout& layout, const TextStyle& style, int pad, std::string high,
                     int ramp_width);

/// Draws the legend's texts on `baseline` and its ramp, `colour(f)` being
/// the colour at fraction f of the ramp.
void draw_bar_legend(cv::Mat& image, const FrameLayout& layout, const TextStyle& style,
                     int baseline, const BarLegend& legend, Rgb (*colour)(double));

}  // namespace mapfkc::render
