// Text for frames and charts: OpenCV's Hershey simplex font, anti-aliased,
// sized by the height of a digit in pixels. Deterministic: no system fonts.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "colour_map.hpp"

namespace mapfkc::render {

/// A number for people: "2", "2.5", "0.25" (at most two decimals, no
/// trailing zeros), and two significant digits below 0.01 ("0.0015").
std::string short_number(double value);

struct TextStyle {
  double scale = 1.0;  // OpenCV font scale
  int thickness = 1;   // stroke, px
};

/// The style whose digits are `height_px` tall (strokes thicken for large text).
TextStyle text_style(double height_px);

/// Width and height (of a digit, above the baseline) of `text`, px.
cv::Size text_size(const std::string& text, const TextStyle& style);

/// Draws `text` with its baseline's left end at (x, baseline) (image pixels).
void draw_text(cv::Mat& image, const std::string& text, int x, int baseline, const TextStyle& style,
               Rgb colour);

/// Draws `text` centred on the continuous pixel position (x, y).
void draw_text_centred(cv::Mat& image, const std::string& text, double x, double y,
                       const TextStyle& style, Rgb colour);

/// Draws `text` turned 90° counter-clockwise (reading upwards), centred on (x, y).
void draw_text_upwards(cv::Mat& image, const std::string& text, double x, double y,
                       const TextStyle& style, Rgb colour, Rgb background);

}  // namespace mapfkc::render
