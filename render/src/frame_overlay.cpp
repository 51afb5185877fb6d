#include "frame_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "subpixel.hpp"
#include "violation_timeline.hpp"

namespace mapfkc::render {
namespace {

constexpr std::size_t kMaxNotes = 4;  // violation lines; the rest are counted

TextStyle bar_style(const FrameLayout& layout) { return text_style(layout.bar_height * 0.42); }

std::string status_text(double t, double speed) {
  char text[64];
  std::snprintf(text, sizeof text, "t = %.2f s", t);
  return std::string(text) + "    playback x" + short_number(speed);
}

}  // namespace

void draw_status_bar(cv::Mat& image, const FrameLayout& layout, double v_max) {
  const cv::Rect bar(0, layout.bar_top, layout.width, layout.bar_height);
  image(bar).setTo(bgr(palette::kBar));
  const TextStyle style = bar_style(layout);
  const int pad = std::max(4, layout.bar_height / 2);
  const int baseline = layout.bar_top + (layout.bar_height + text_size("0", style).height) / 2;
  // Right to left: "speed 0 [ramp] v_max m/s", if it leaves room for the time.
  const std::string low = "0";
  const std::string high = short_number(v_max) + " m/s";
  const std::string title = "speed";
  const int ramp_width = std::clamp(layout.width / 6, 40, 240);
  const int gap = std::max(3, text_size(" ", style).width);
  const int high_x = layout.width - pad - text_size(high, style).width;
  const int ramp_right = high_x - gap;
  const int ramp_left = ramp_right - ramp_width;
  const int low_x = ramp_left - gap - text_size(low, style).width;
  const int title_x = low_x - 2 * gap - text_size(title, style).width;
  const int status_right = pad + text_size(status_text(9999.99, 10.25), style).width;
  if (title_x < status_right + 2 * gap) return;
  draw_text(image, title, title_x, baseline, style, palette::kBarText);
  draw_text(image, low, low_x, baseline, style, palette::kBarText);
  draw_text(image, high, high_x, baseline, style, palette::kBarText);
  const int ramp_height = std::max(4, layout.bar_height / 3);
  const int ramp_top = layout.bar_top + (layout.bar_height - ramp_height) / 2;
  for (int x = ramp_left; x < ramp_right; ++x) {
    const double f = (x + 0.5 - ramp_left) / ramp_width;
    image(cv::Rect(x, ramp_top, 1, ramp_height)).setTo(bgr(speed_colour(f)));
  }
}

void draw_status_text(cv::Mat& image, const FrameLayout& layout, double t, double speed) {
  const TextStyle style = bar_style(layout);
  const int pad = std::max(4, layout.bar_height / 2);
  const int baseline = layout.bar_top + (layout.bar_height + text_size("0", style).height) / 2;
  draw_text(image, status_text(t, speed), pad, baseline, style, palette::kBarText);
}

AgentLabel fit_label(int id, double radius_px) {
  AgentLabel label;
  label.text = std::to_string(id);
  // Inside the heading notch, which starts at 0.68 r.
  double height = radius_px * 0.7;
  if (height < 6.0) return label;
  label.style = text_style(height);
  const double width = text_size(label.text, label.style).width;
  const double room = radius_px * 1.2;
  if (width > room) {
    height *= room / width;
    if (height < 6.0) return label;
    label.style = text_style(height);
  }
  label.fits = true;
  return label;
}

void draw_label(cv::Mat& image, const AgentLabel& label, double x, double y, Rgb fill) {
  const Rgb ink = luminance(fill) > 0.5 ? palette::kBlack : palette::kWhite;
  draw_text_centred(image, label.text, x, y, label.style, ink);
}

void draw_violation_notes(cv::Mat& image, const FrameLayout& layout,
                          const std::vector<const Violation*>& violations) {
  if (violations.empty()) return;
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < violations.size() && i < kMaxNotes; ++i) {
    lines.push_back(describe_violation(*violations[i]));
  }
  if (violations.size() > kMaxNotes) {
    lines.push_back("and " + std::to_string(violations.size() - kMaxNotes) + " more");
  }
  const TextStyle style = bar_style(layout);
  const int line_height = text_size("0", style).height * 2;
  const int pad = std::max(3, line_height / 3);
  int width = 0;
  for (const std::string& line : lines) width = std::max(width, text_size(line, style).width);
  const cv::Rect box =
      cv::Rect(pad, pad, width + 2 * pad, static_cast<int>(lines.size()) * line_height + pad) &
      cv::Rect(0, 0, layout.width, layout.bar_top);
  if (box.empty()) return;
  cv::Mat area = image(box);
  area.convertTo(area, -1, 0.3, 0.0);  // darken what is under the notes
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int baseline = box.y + pad / 2 + static_cast<int>(i + 1) * line_height - line_height / 4;
    draw_text(image, lines[i], box.x + pad, baseline, style, Rgb{255, 120, 110});
  }
}

}  // namespace mapfkc::render
