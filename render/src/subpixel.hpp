// OpenCV drawing at sub-pixel precision: OpenCV puts integer point (i, j) at
// the centre of pixel (i, j) and takes fixed-point coordinates with `shift`
// fractional bits; the renderer's continuous coordinates put pixel (i, j)
// over [i, i+1] × [j, j+1].
#pragma once

#include <cmath>
#include <opencv2/core.hpp>

#include "colour_map.hpp"

namespace mapfkc::render {

inline constexpr int kShift = 4;  // 1/16 px
inline constexpr double kShiftScale = 1 << kShift;

/// A continuous pixel position as an OpenCV fixed-point point (with kShift).
inline cv::Point fixed_point(double x, double y) {
  return {static_cast<int>(std::lround((x - 0.5) * kShiftScale)),
          static_cast<int>(std::lround((y - 0.5) * kShiftScale))};
}

/// A length in px as an OpenCV fixed-point length (with kShift).
inline int fixed_length(double length) {
  return static_cast<int>(std::lround(length * kShiftScale));
}

/// The OpenCV colour (BGR order) of an Rgb.
inline cv::Scalar bgr(Rgb c) { return {double(c.b), double(c.g), double(c.r)}; }

}  // namespace mapfkc::render
