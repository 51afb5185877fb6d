#include "colour_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mapfkc::render {
namespace {

// Key colours of viridis at fractions 0, 1/6, …, 1, interpolated linearly.
constexpr std::array<Rgb, 7> kSpeedKeys{{{68, 1, 84},
                                         {68, 57, 131},
                                         {49, 104, 142},
                                         {33, 145, 140},
                                         {53, 183, 121},
                                         {144, 215, 67},
                                         {253, 231, 37}}};

// Key colours of inferno at fractions 0, 1/6, …, 1.
constexpr std::array<Rgb, 7> kHeatKeys{{{0, 0, 4},
                                        {50, 10, 94},
                                        {120, 28, 109},
                                        {187, 55, 84},
                                        {237, 105, 37},
                                        {251, 180, 26},
                                        {252, 255, 164}}};

// Mutually distinct colours that read on white and in print: blues, greens,
// teals and an ochre, none within CIELAB distance 40 of a
// violation class's red, orange or violet (tests/render/test_chart.cpp), so
// that a line is never read as a violation mark.
constexpr std::array<Rgb, 12> kSeries{{{31, 119, 180},
                                       {44, 160, 44},
                                       {23, 190, 207},
                                       {188, 189, 34},
                                       {0, 90, 60},
                                       {13, 60, 140},
                                       {0, 150, 136},
                                       {120, 160, 200},
                                       {100, 130, 20},
                                       {80, 200, 255},
                                       {0, 200, 120},
                                       {110, 90, 20}}};

std::uint8_t mix(std::uint8_t a, std::uint8_t b, double w) {
  return static_cast<std::uint8_t>(std::lround(a + (b - a) * w));
}

Rgb ramp(const std::array<Rgb, 7>& keys, double f) {
  if (!(f > 0.0)) return keys.front();  // also NaN
  if (f >= 1.0) return keys.back();
  const double scaled = f * static_cast<double>(keys.size() - 1);
  const auto i = static_cast<std::size_t>(scaled);
  const double w = scaled - static_cast<double>(i);
  const Rgb& a = keys[i];
  const Rgb& b = keys[i + 1];
  return {mix(a.r, b.r, w), mix(a.g, b.g, w), mix(a.b, b.b, w)};
}

}  // namespace

Rgb speed_colour(double f) { return ramp(kSpeedKeys, f); }

Rgb heat_colour(double f) { return ramp(kHeatKeys, f); }

Rgb class_colour(ViolationClass klass) {
  const Colour c = colours_of(klass).ring;
  return {c.r, c.g, c.b};
}

Rgb blend(Rgb c, Rgb towards, double w) {
  return {mix(c.r, towards.r, w), mix(c.g, towards.g, w), mix(c.b, towards.b, w)};
}

Rgb series_colour(std::size_t index) { return kSeries[index % kSeries.size()]; }

double luminance(Rgb c) { return (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) / 255.0; }

}  // namespace mapfkc::render
