#include "chart_axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "mapfkc/format/number_text.hpp"
#include "subpixel.hpp"

namespace mapfkc::render {

Ticks nice_ticks(double lo, double hi, int target) {
  Ticks ticks;
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double residual = raw / magnitude;
  const double unit = residual < 1.5 ? 1 : residual < 3 ? 2 : residual < 7 ? 5 : 10;
  ticks.step = unit * magnitude;
  ticks.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(ticks.step) + 1e-9)));
  const double first = std::ceil(lo / ticks.step - 1e-9);
  for (double k = first; k * ticks.step <= hi + ticks.step * 1e-9; k += 1) {
    ticks.values.push_back(k * ticks.step);
  }
  return ticks;
}

std::string tick_label(double value, int decimals) { return fixed_decimals(value, decimals); }

namespace {

/// The pixel column or row holding the continuous coordinate `c`.
int pixel_of(double c) { return static_cast<int>(std::floor(c)); }

}  // namespace

void draw_grid_lines(cv::Mat& image, const ChartPanel& panel, const Ticks& time,
                     const Ticks& value) {
  // Crisp one-pixel lines: axis-aligned lines need no anti-aliasing.
  const cv::Scalar grid = bgr(palette::kChartGrid);
  const int bottom = panel.top + panel.height - 1;
  const int right = panel.left + panel.width - 1;
  for (double t : time.values) {
    const int x = std::min(pixel_of(panel.x_of(t)), right);
    cv::line(image, {x, panel.top}, {x, bottom}, grid, 1, cv::LINE_8);
  }
  for (double v : value.values) {
    const int y = std::min(pixel_of(panel.y_of(v)), bottom);
    cv::line(image, {panel.left, y}, {right, y}, grid, 1, cv::LINE_8);
  }
}

void draw_axes(cv::Mat& image, const ChartPanel& panel, const Ticks& time, const Ticks& value,
               bool time_labels, const AxesStyle& style) {
  const cv::Scalar ink = bgr(palette::kChartText);
  // The frame lies just outside the plot area, `line_px` thick.
  const int w = style.line_px;
  const int left = panel.left - w;
  const int top = panel.top - w;
  const int right = panel.left + panel.width;
  const int bottom = panel.top + panel.height;
  image(cv::Rect(left, top, right + w - left, w)).setTo(ink);
  image(cv::Rect(left, bottom, right + w - left, w)).setTo(ink);
  image(cv::Rect(left, top, w, bottom + w - top)).setTo(ink);
  image(cv::Rect(right, top, w, bottom + w - top)).setTo(ink);
  for (double t : time.values) {
    const int x = std::min(pixel_of(panel.x_of(t)), right - 1);
    image(cv::Rect(x - (w - 1) / 2, bottom + w, w, style.tick_px)).setTo(ink);
    if (time_labels) {
      const std::string label = tick_label(t, time.decimals);
      const cv::Size size = text_size(label, style.text);
      draw_text(image, label, x - size.width / 2, bottom + w + style.tick_px + size.height * 3 / 2,
                style.text, palette::kChartText);
    }
  }
  for (double v : value.values) {
    const int y = std::min(pixel_of(panel.y_of(v)), bottom - 1);
    image(cv::Rect(left - style.tick_px, y - (w - 1) / 2, style.tick_px, w)).setTo(ink);
    const std::string label = tick_label(v, value.decimals);
    const cv::Size size = text_size(label, style.text);
    draw_text(image, label, left - style.tick_px - size.width - size.height / 2,
              y + size.height / 2, style.text, palette::kChartText);
  }
}

void draw_limit_line(cv::Mat& image, const ChartPanel& panel, double value, int line_px) {
  const double y = panel.y_of(value);
  if (y < panel.top || y > panel.top + panel.height) return;
  const cv::Scalar colour = bgr(palette::kChartLimit);
  const double dash = 8.0 * line_px;
  const double gap = 5.0 * line_px;
  const double right = panel.left + panel.width;
  for (double x = panel.left; x < right; x += dash + gap) {
    cv::line(image, fixed_point(x, y), fixed_point(std::min(right, x + dash), y), colour, line_px,
             cv::LINE_AA, kShift);
  }
}

void draw_limit_label(cv::Mat& image, const ChartPanel& panel, double value,
                      const std::string& label, const TextStyle& text, int line_px) {
  const double y = panel.y_of(value);
  if (y < panel.top || y > panel.top + panel.height) return;
  const cv::Size size = text_size(label, text);
  const int x = panel.left + panel.width - size.width - size.height / 2;
  // Above the line, or below it where the panel's top is too close.
  int baseline = static_cast<int>(std::lround(y)) - size.height / 2 - line_px;
  if (baseline - size.height * 3 / 2 < panel.top) baseline += size.height * 2 + 2 * line_px;
  const int pad = std::max(2, size.height / 4);
  const cv::Rect box =
      cv::Rect(x - pad, baseline - size.height - pad, size.width + 2 * pad, size.height + 2 * pad) &
      cv::Rect(0, 0, image.cols, image.rows);
  image(box).setTo(bgr(palette::kWhite));
  draw_text(image, label, x, baseline, text, palette::kChartLimit);
}

}  // namespace mapfkc::render
