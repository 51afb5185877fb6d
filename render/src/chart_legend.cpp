#include "chart_legend.hpp"

#include <opencv2/imgproc.hpp>

#include "subpixel.hpp"

namespace mapfkc::render {
namespace {

constexpr std::size_t kMaxEntries = 12;  // more agents are counted, not listed

int sample_width(const ChartMetrics& m) { return static_cast<int>(std::lround(m.text_px * 2.2)); }
int line_height(const ChartMetrics& m) { return static_cast<int>(std::lround(m.text_px * 1.9)); }

}  // namespace

Legend make_legend(const Plan& plan, const std::vector<std::size_t>& chosen, bool defaulted,
                   bool violations, const ChartMetrics& m) {
  Legend legend;
  if (defaulted && chosen.size() == plan.agents.size()) {
    legend.header = {"all " + std::to_string(chosen.size()) + " agents"};
  } else if (defaulted) {
    legend.header = {"the " + std::to_string(chosen.size()) + " longest",
                     "of " + std::to_string(plan.agents.size()) + " agents"};
  }
  const std::size_t listed = chosen.size() > kMaxEntries ? kMaxEntries - 1 : chosen.size();
  for (std::size_t i = 0; i < listed; ++i) {
    legend.entries.push_back("agent " + std::to_string(plan.agents[chosen[i]].id));
  }
  if (listed < chosen.size()) {
    legend.entries.push_back("and " + std::to_string(chosen.size() - listed) + " more");
  }
  legend.violations = violations;
  const int indent = sample_width(m) + line_height(m) / 3;
  for (const std::string& line : legend.header) {
    legend.width = std::max(legend.width, text_size(line, m.small).width);
  }
  for (const std::string& line : legend.entries) {
    legend.width = std::max(legend.width, indent + text_size(line, m.small).width);
  }
  if (violations)
    legend.width = std::max(legend.width, indent + text_size("violation", m.small).width);
  return legend;
}

void draw_legend(cv::Mat& image, const Legend& legend, const std::vector<Rgb>& colours, int left,
                 int top, const ChartMetrics& m) {
  const int step = line_height(m);
  const int sample = sample_width(m);
  const int indent = sample + step / 3;
  int baseline = top + static_cast<int>(m.text_px);
  for (const std::string& line : legend.header) {
    draw_text(image, line, left, baseline, m.small, palette::kChartText);
    baseline += step;
  }
  for (std::size_t i = 0; i < legend.entries.size(); ++i) {
    const double y = baseline - m.text_px / 2.0;
    const bool counted_rest = i + 1 == legend.entries.size() && i + 1 < colours.size();
    if (i < colours.size() && !counted_rest) {
      cv::line(image, fixed_point(left, y), fixed_point(left + sample, y), bgr(colours[i]),
               m.line_px + 1, cv::LINE_AA, kShift);
    }
    draw_text(image, legend.entries[i], left + indent, baseline, m.small, palette::kChartText);
    baseline += step;
  }
  if (legend.violations) {
    cv::circle(image, fixed_point(left + sample / 2.0, baseline - m.text_px / 2.0),
               fixed_length(m.text_px * 0.45), bgr(palette::kViolation), m.line_px, cv::LINE_AA,
               kShift);
    draw_text(image, "violation", left + indent, baseline, m.small, palette::kChartText);
  }
}

}  // namespace mapfkc::render
