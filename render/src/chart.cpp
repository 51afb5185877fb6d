#include "mapfkc/render/chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <string>
#include <unordered_map>

#include "chart_axes.hpp"
#include "chart_series.hpp"
#include "colour_map.hpp"
#include "mapfkc/format/file_io.hpp"
#include "mapfkc/format/input_error.hpp"
#include "output_file.hpp"
#include "subpixel.hpp"
#include "text_drawing.hpp"

namespace mapfkc::render {
namespace {

constexpr std::size_t kDefaultAgents = 5;   // "a few with the longest plans"
constexpr std::size_t kLegendEntries = 12;  // more are counted, not listed
const std::string kOptions = "chart options";

/// The limits to draw: the report's (what the plan was judged by) or the plan's model.
struct Limits {
  double v_max = 0.0;
  std::optional<double> a_max;
  std::optional<double> d_max;
};

Limits limits_of(const Plan& plan, const Report* report) {
  if (report != nullptr) return {report->limits.v_max, report->limits.a_max, report->limits.d_max};
  return {plan.model.v_max, plan.model.a_max, plan.model.d_max};
}

std::vector<std::size_t> chosen_agents(const Plan& plan, const ChartOptions& options) {
  if (options.agents.empty()) return longest_plans(plan, kDefaultAgents);
  std::unordered_map<int, std::size_t> index_of;
  for (std::size_t i = 0; i < plan.agents.size(); ++i) index_of.emplace(plan.agents[i].id, i);
  std::vector<std::size_t> chosen;
  for (int id : options.agents) {
    const auto found = index_of.find(id);
    if (found == index_of.end()) {
      throw InputError(kOptions, "agents", "the plan has no agent with id " + std::to_string(id));
    }
    if (std::find(chosen.begin(), chosen.end(), found->second) == chosen.end()) {
      chosen.push_back(found->second);
    }
  }
  return chosen;
}

std::string number_text(double value) {
  std::string s = tick_label(value, 2);
  while (s.find('.') != std::string::npos && (s.back() == '0' || s.back() == '.')) {
    const bool dot = s.back() == '.';
    s.pop_back();
    if (dot) break;
  }
  return s;
}

/// Sizes of the chart's parts, all derived from the image size.
struct ChartMetrics {
  double text_px = 12;  // digit height
  int line_px = 2;      // data lines
  TextStyle text;
  TextStyle small;
  AxesStyle axes;
};

ChartMetrics metrics_for(int width, int height) {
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

struct Legend {
  std::vector<std::string> header;  // lines above the entries
  std::vector<std::string> entries;
  bool violations = false;  // add a "violation" entry
  int width = 0;
};

void draw_series_line(cv::Mat& image, const ChartPanel& panel,
                      const std::vector<SeriesPoint>& points, Rgb colour, int line_px) {
  if (points.size() < 2) return;
  // Draw inside the panel only: the panel is the clipping region.
  cv::Mat area = image(cv::Rect(panel.left, panel.top, panel.width, panel.height));
  std::vector<cv::Point> fixed;
  fixed.reserve(points.size());
  for (const SeriesPoint& p : points) {
    const double y =
        std::clamp(panel.y_of(p.value), panel.top - 1e4, panel.top + panel.height + 1e4);
    fixed.push_back(fixed_point(panel.x_of(p.t) - panel.left, y - panel.top));
  }
  cv::polylines(area, fixed, false, bgr(colour), line_px, cv::LINE_AA, kShift);
}

void draw_jumps(cv::Mat& image, const ChartPanel& panel, const std::vector<Jump>& jumps, Rgb colour,
                int line_px) {
  for (const Jump& jump : jumps) {
    const double x = panel.x_of(jump.t);
    const double y0 = panel.y_of(0.0);
    const double y1 = jump.sign > 0 ? panel.top : panel.top + panel.height;
    cv::line(image, fixed_point(x, y0), fixed_point(x, y1), bgr(colour), line_px, cv::LINE_AA,
             kShift);
  }
}

void draw_marker(cv::Mat& image, const ChartPanel& panel, double t, double value, int radius_px,
                 int line_px) {
  const double y = panel.y_of(value);
  if (y < panel.top || y > panel.top + panel.height) return;
  cv::circle(image, fixed_point(panel.x_of(t), y), fixed_length(radius_px),
             bgr(palette::kViolation), line_px, cv::LINE_AA, kShift);
}

void draw_legend(cv::Mat& image, const Legend& legend, const std::vector<Rgb>& colours, int left,
                 int top, const ChartMetrics& m) {
  const int line_height = static_cast<int>(std::lround(m.text_px * 1.9));
  const int sample = static_cast<int>(std::lround(m.text_px * 2.2));
  int baseline = top + static_cast<int>(m.text_px);
  for (const std::string& line : legend.header) {
    draw_text(image, line, left, baseline, m.small, palette::kChartText);
    baseline += line_height;
  }
  for (std::size_t i = 0; i < legend.entries.size(); ++i) {
    const double y = baseline - m.text_px / 2.0;
    if (i < colours.size()) {
      cv::line(image, fixed_point(left, y), fixed_point(left + sample, y), bgr(colours[i]),
               m.line_px + 1, cv::LINE_AA, kShift);
    }
    draw_text(image, legend.entries[i], left + sample + line_height / 3, baseline, m.small,
              palette::kChartText);
    baseline += line_height;
  }
  if (legend.violations) {
    cv::circle(image, fixed_point(left + sample / 2.0, baseline - m.text_px / 2.0),
               fixed_length(m.text_px * 0.45), bgr(palette::kViolation), m.line_px, cv::LINE_AA,
               kShift);
    draw_text(image, "violation", left + sample + line_height / 3, baseline, m.small,
              palette::kChartText);
  }
}

Legend make_legend(const Plan& plan, const std::vector<std::size_t>& chosen, bool defaulted,
                   bool violations, const ChartMetrics& m) {
  Legend legend;
  if (defaulted && chosen.size() == plan.agents.size()) {
    legend.header = {"all " + std::to_string(chosen.size()) + " agents"};
  } else if (defaulted) {
    legend.header = {"the " + std::to_string(chosen.size()) + " longest",
                     "of " + std::to_string(plan.agents.size()) + " agents"};
  }
  const std::size_t listed = chosen.size() > kLegendEntries ? kLegendEntries - 1 : chosen.size();
  for (std::size_t i = 0; i < listed; ++i) {
    legend.entries.push_back("agent " + std::to_string(plan.agents[chosen[i]].id));
  }
  if (listed < chosen.size())
    legend.entries.push_back(std::to_string(chosen.size() - listed) + " more");
  legend.violations = violations;
  const int sample = static_cast<int>(std::lround(m.text_px * 2.2 + m.text_px * 0.7));
  for (const std::string& line : legend.header)
    legend.width = std::max(legend.width, text_size(line, m.small).width);
  for (const std::string& line : legend.entries) {
    legend.width = std::max(legend.width, sample + text_size(line, m.small).width);
  }
  legend.width = std::max(legend.width, sample + text_size("violation", m.small).width);
  return legend;
}

/// Values in [lo, hi] padded by `pad` of the range on each side.
std::pair<double, double> padded(double lo, double hi, double pad_lo, double pad_hi) {
  if (!(hi > lo)) {
    lo -= 1;
    hi += 1;
  }
  const double range = hi - lo;
  return {lo - range * pad_lo, hi + range * pad_hi};
}

}  // namespace

ChartInfo render_chart(const Plan& plan, const Report* report, const ChartOptions& options,
                       const std::filesystem::path& out_png) {
  if (options.width < 200 || options.height < 150 || options.width > 8192 ||
      options.height > 8192) {
    throw InputError(kOptions, "size",
                     "must be between 200x150 and 8192x8192 px, found " +
                         std::to_string(options.width) + "x" + std::to_string(options.height));
  }
  if (!has_extension(out_png, ".png"))
    throw InputError(out_png.string(), "", "a chart must be a .png file");
  if (plan.agents.empty()) throw InputError(kOptions, "agents", "the plan has no agents to chart");
  TemporaryOutput temporary(out_png);  // checks the folder before the work

  const std::vector<std::size_t> chosen = chosen_agents(plan, options);
  const bool defaulted = options.agents.empty();
  const Limits limits = limits_of(plan, report);

  // Time and value ranges over the chosen agents.
  double t_lo = 0.0;
  double t_hi = 0.0;
  double v_hi = limits.v_max;
  double a_lo = limits.d_max ? -*limits.d_max : 0.0;
  double a_hi = limits.a_max ? *limits.a_max : 0.0;
  for (std::size_t i : chosen) {
    const std::vector<State>& states = plan.agents[i].states;
    t_lo = std::min(t_lo, states.front().t);
    t_hi = std::max(t_hi, states.back().t);
    for (const State& s : states) v_hi = std::max(v_hi, s.v);
    for (const SeriesPoint& p : acceleration_series(plan.agents[i], states.back().t).steps) {
      a_lo = std::min(a_lo, p.value);
      a_hi = std::max(a_hi, p.value);
    }
  }
  if (!(t_hi > t_lo)) t_hi = t_lo + 1.0;

  // Violations of the chosen agents that a speed chart can show.
  std::vector<std::pair<std::size_t, const Violation*>> marks;  // (slot in chosen, violation)
  if (report != nullptr) {
    for (const Violation& v : report->violations) {
      if (v.type != "speed" && v.type != "acceleration" && v.type != "deceleration") continue;
      for (std::size_t slot = 0; slot < chosen.size(); ++slot) {
        if (std::find(v.agents.begin(), v.agents.end(), plan.agents[chosen[slot]].id) !=
            v.agents.end()) {
          marks.push_back({slot, &v});
        }
      }
    }
  }

  const ChartMetrics m = metrics_for(options.width, options.height);
  const Legend legend = make_legend(plan, chosen, defaulted, !marks.empty(), m);
  const int margin_left = static_cast<int>(std::lround(m.text_px * 7.0));
  const int margin_right = legend.width + static_cast<int>(std::lround(m.text_px * 2.5));
  const int margin_top = static_cast<int>(std::lround(m.text_px * 3.2));
  const int margin_bottom = static_cast<int>(std::lround(m.text_px * 4.6));
  const int gap = static_cast<int>(std::lround(m.text_px * 1.6));
  const int plot_width = std::max(20, options.width - margin_left - margin_right);
  const int plot_height = std::max(20, options.height - margin_top - margin_bottom);

  ChartInfo info;
  for (std::size_t i : chosen) info.agents.push_back(plan.agents[i].id);
  info.speed = {margin_left, margin_top, plot_width, plot_height, t_lo, t_hi, 0, 1};
  if (options.accel) {
    const int speed_height = (plot_height - gap) * 3 / 5;
    info.speed.height = speed_height;
    ChartPanel accel = info.speed;
    accel.top = margin_top + speed_height + gap;
    accel.height = plot_height - speed_height - gap;
    std::tie(accel.value_min, accel.value_max) = padded(a_lo, a_hi, 0.12, 0.12);
    info.accel = accel;
  }
  std::tie(info.speed.value_min, info.speed.value_max) = padded(0.0, v_hi, 0.03, 0.1);

  cv::Mat image(options.height, options.width, CV_8UC3, bgr(palette::kWhite));
  const Ticks time_ticks =
      nice_ticks(t_lo, t_hi, std::max(3, plot_width / static_cast<int>(m.text_px * 7)));
  const Ticks speed_ticks =
      nice_ticks(info.speed.value_min, info.speed.value_max,
                 std::max(2, info.speed.height / static_cast<int>(m.text_px * 4)));
  draw_grid_lines(image, info.speed, time_ticks, speed_ticks);
  draw_limit_line(image, info.speed, limits.v_max, "v_max " + number_text(limits.v_max) + " m/s",
                  m.small, m.axes.line_px + 1);
  Ticks accel_ticks;
  if (info.accel) {
    const ChartPanel& accel = *info.accel;
    accel_ticks = nice_ticks(accel.value_min, accel.value_max,
                             std::max(2, accel.height / static_cast<int>(m.text_px * 4)));
    draw_grid_lines(image, accel, time_ticks, accel_ticks);
    if (limits.a_max) {
      draw_limit_line(image, accel, *limits.a_max, "a_max " + number_text(*limits.a_max) + " m/s^2",
                      m.small, m.axes.line_px + 1);
    }
    if (limits.d_max) {
      draw_limit_line(image, accel, -*limits.d_max,
                      "-d_max -" + number_text(*limits.d_max) + " m/s^2", m.small,
                      m.axes.line_px + 1);
    }
  }

  std::vector<Rgb> colours;
  for (std::size_t slot = 0; slot < chosen.size(); ++slot) {
    const PlanAgent& agent = plan.agents[chosen[slot]];
    const Rgb colour = series_colour(slot);
    colours.push_back(colour);
    draw_series_line(image, info.speed, speed_series(agent, t_hi), colour, m.line_px);
    if (info.accel) {
      const AccelerationSeries series = acceleration_series(agent, t_hi);
      draw_series_line(image, *info.accel, series.steps, colour, m.line_px);
      draw_jumps(image, *info.accel, series.jumps, colour, m.line_px);
    }
  }
  const int marker_px = static_cast<int>(std::lround(m.text_px * 0.6));
  for (const auto& [slot, v] : marks) {
    const PlanAgent& agent = plan.agents[chosen[slot]];
    draw_marker(image, info.speed, v->t, speed_at(agent, v->t), marker_px, m.line_px);
    if (info.accel && v->type != "speed") {
      draw_marker(image, *info.accel, v->t, acceleration_at(agent, v->t), marker_px, m.line_px);
    }
  }

  draw_axes(image, info.speed, time_ticks, speed_ticks, !info.accel, m.axes);
  if (info.accel) draw_axes(image, *info.accel, time_ticks, accel_ticks, true, m.axes);

  // Titles and axis names.
  const std::string title =
      options.accel ? "Speed and acceleration against time" : "Speed against time";
  draw_text(image, title, margin_left, static_cast<int>(std::lround(m.text_px * 1.9)), m.text,
            palette::kChartText);
  const int bottom =
      (info.accel ? info.accel->top + info.accel->height : info.speed.top + info.speed.height);
  const std::string time_name = "time (s)";
  draw_text(image, time_name, margin_left + (plot_width - text_size(time_name, m.text).width) / 2,
            bottom + static_cast<int>(std::lround(m.text_px * 3.9)), m.text, palette::kChartText);
  const double name_x = m.text_px * 1.3;
  draw_text_upwards(image, "speed (m/s)", name_x, info.speed.top + info.speed.height / 2.0, m.text,
                    palette::kChartText, palette::kWhite);
  if (info.accel) {
    draw_text_upwards(image, "accel. (m/s^2)", name_x, info.accel->top + info.accel->height / 2.0,
                      m.text, palette::kChartText, palette::kWhite);
  }
  // The legend, beside (no over) the data.
  const int legend_left = margin_left + plot_width + static_cast<int>(std::lround(m.text_px * 1.5));
  draw_legend(image, legend, colours, legend_left, margin_top, m);

  write_png(image, temporary.path(), out_png);
  temporary.commit();
  return info;
}

}  // namespace mapfkc::render
