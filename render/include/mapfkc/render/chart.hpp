// Velocity-profile charts: each chosen agent's speed against time, drawn from
// the plan's states as the exact piecewise-linear function they define
// (constant acceleration between states), optionally with acceleration below.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"

namespace mapfkc::render {

struct ChartOptions {
  int width = 1280;         // px
  int height = 720;         // px
  std::vector<int> agents;  // ids; empty = a few with the longest plans
  bool accel = false;       // add the acceleration panel
};

/// Where one panel's data lands in the image, so that callers (and tests)
/// can find a data point: pixel x of time t is x_of(t), pixel y of value v
/// is y_of(v), in continuous coordinates (pixel i spans [i, i+1]).
struct ChartPanel {
  int left = 0, top = 0, width = 0, height = 0;  // plot area, px
  double t_min = 0, t_max = 1;                   // s
  double value_min = 0, value_max = 1;           // m/s or m/s^2

  double x_of(double t) const { return left + (t - t_min) / (t_max - t_min) * width; }
  double y_of(double value) const {
    return top + (value_max - value) / (value_max - value_min) * height;
  }
};

struct ChartInfo {
  std::vector<int> agents;          // which were drawn, in legend order
  ChartPanel speed;                 // speed against time
  std::optional<ChartPanel> accel;  // acceleration, with ChartOptions::accel
};

/// Draws the chart to `out_png` (which must end in .png). With a `report`,
/// its limits are drawn and the chosen agents' speed and acceleration
/// violations are marked. InputError for unknown agent ids, bad sizes or an
/// unwritable output; a failure leaves no file.
ChartInfo render_chart(const Plan& plan, const Report* report, const ChartOptions& options,
                       const std::filesystem::path& out_png);

}  // namespace mapfkc::render
