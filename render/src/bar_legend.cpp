#include "bar_legend.hpp"

#include <algorithm>
#include <utility>

#include "subpixel.hpp"

namespace mapfkc::render {

BarLegend bar_legend(const FrameLayout& layout, const TextStyle& style, int pad, std::string high,
                     int ramp_width) {
  BarLegend legend;
  legend.high = std::move(high);
  legend.gap = std::max(3, text_size(" ", style).width);
  legend.high_x = layout.width - pad - text_size(legend.high, style).width;
  legend.ramp_right = legend.high_x - legend.gap;
  legend.ramp_left = legend.ramp_right - ramp_width;
  legend.low_x = legend.ramp_left - legend.gap - text_size(legend.low, style).width;
  return legend;
}

void draw_bar_legend(cv::Mat& image, const FrameLayout& layout, const TextStyle& style,
                     int baseline, const BarLegend& legend, Rgb (*colour)(double)) {
  draw_text(image, legend.low, legend.low_x, baseline, style, palette::kBarText);
  draw_text(image, legend.high, legend.high_x, baseline, style, palette::kBarText);
  const int ramp_width = legend.ramp_right - legend.ramp_left;
  const int ramp_height = std::max(4, layout.bar_height / 3);
  const int ramp_top = layout.bar_top + (layout.bar_height - ramp_height) / 2;
  for (int x = legend.ramp_left; x < legend.ramp_right; ++x) {
    const double f = (x + 0.5 - legend.ramp_left) / ramp_width;
    image(cv::Rect(x, ramp_top, 1, ramp_height)).setTo(bgr(colour(f)));
  }
}

}  // namespace mapfkc::render
