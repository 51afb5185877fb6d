#include "frame_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "bar_legend.hpp"
#include "mapfkc/format/number_text.hpp"
#include "subpixel.hpp"
#include "violation_timeline.hpp"

namespace mapfkc::render {
namespace {

constexpr std::size_t kMaxNotes = 4;  // violation lines; the rest are counted

TextStyle bar_style(const FrameLayout& layout) { return text_style(layout.bar_height * 0.42); }

std::string status_text(double t, double speed) {
  return "t = " + fixed_decimals(t, 2) + " s    playback x" + short_number(speed);
}

}  // namespace

void draw_status_bar(cv::Mat& image, const FrameLayout& layout, double v_max) {
  const cv::Rect bar(0, layout.bar_top, layout.width, layout.bar_height);
  image(bar).setTo(bgr(palette::kBar));
  const TextStyle style = bar_style(layout);
  const int pad = std::max(4, layout.bar_height / 2);
  const int baseline = layout.bar_top + (layout.bar_height + text_size("0", style).height) / 2;
  // Right to left: "speed 0 [ramp] v_max m/s", if it leaves room for the time.
  const BarLegend legend = bar_legend(layout, style, pad, short_number(v_max) + " m/s",
                                      std::clamp(layout.width / 6, 40, 240));
  const std::string title = "speed";
  const int title_x = legend.low_x - 2 * legend.gap - text_size(title, style).width;
  const int status_right = pad + text_size(status_text(9999.99, 10.25), style).width;
  if (title_x < status_right + 2 * legend.gap) return;
  draw_text(image, title, title_x, baseline, style, palette::kBarText);
  draw_bar_legend(image, layout, style, baseline, legend, speed_colour);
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

void draw_label_beside(cv::Mat& image, const std::string& text, double x, double y,
                       double radius_px, const FrameLayout& layout, bool prefer_left) {
  const TextStyle style = text_style(std::clamp(layout.bar_height * 0.34, 8.0, 14.0));
  const cv::Size size = text_size(text, style);
  const int pad = 2;
  const int w = size.width + 2 * pad;
  const int h = size.height + 2 * pad;
  const int gap = static_cast<int>(std::lround(radius_px)) + 2;
  const int cx = static_cast<int>(std::lround(x));
  const int cy = static_cast<int>(std::lround(y));
  const cv::Rect right(cx + gap, cy - h / 2, w, h);
  const cv::Rect left(cx - gap - w, cy - h / 2, w, h);
  const cv::Rect below(cx - w / 2, cy + gap, w, h);
  const cv::Rect above(cx - w / 2, cy - gap - h, w, h);
  const cv::Rect view(layout.view_left, layout.view_top, layout.view_width, layout.view_height);
  for (const cv::Rect& box :
       {prefer_left ? left : right, prefer_left ? right : left, below, above}) {
    if ((box & view) != box) continue;
    image(box).setTo(bgr(palette::kBar));
    draw_text(image, text, box.x + pad, box.y + pad + size.height, style, palette::kWhite);
    return;
  }
}

void draw_follow_mark(cv::Mat& image, double x, double y, double radius_px,
                      const FrameLayout& layout) {
  const cv::Rect view(layout.view_left, layout.view_top, layout.view_width, layout.view_height);
  cv::Mat area = image(view);
  const cv::Point centre = fixed_point(x - view.x, y - view.y);
  // Outside a violation ring (scene_shaders.hpp: its outer edge at
  // r + max(1, 0.12 r) + max(1.5, 0.3 r)), so that both show.
  const double class_ring = std::max(1.0, 0.12 * radius_px) + std::max(1.5, 0.3 * radius_px);
  const int width = std::max(2, static_cast<int>(std::lround(radius_px * 0.15)));
  const double middle = radius_px + class_ring + 1.5 + width / 2.0;
  cv::circle(area, centre, fixed_length(middle), bgr(palette::kBar), width + 2, cv::LINE_AA,
             kShift);
  cv::circle(area, centre, fixed_length(middle), bgr(palette::kWhite), width, cv::LINE_AA, kShift);
}

void draw_goal_labels(const Plan& plan, const FrameLayout& layout, cv::Mat& image) {
  const double px = std::clamp(layout.scale * 0.32, 0.0, 13.0);
  if (px < 7.0) return;  // smaller than a readable digit
  const TextStyle style = text_style(px);
  const double half = std::max(1.5, 0.2 * layout.scale);
  for (const PlanAgent& agent : plan.agents) {
    const double x = layout.px(agent.goal.x) + half + 1;
    const double y = layout.py(agent.goal.y) + half + text_size("0", style).height / 2.0;
    draw_text(image, std::to_string(agent.id), static_cast<int>(std::lround(x)),
              static_cast<int>(std::lround(y)), style, palette::kGoalText);
  }
}

void draw_notes_panel(cv::Mat& image, const FrameLayout& layout, const ClassCounts& counts) {
  if (layout.panel_height <= 0) return;
  image(cv::Rect(0, layout.panel_top, layout.width, layout.panel_height))
      .setTo(bgr(palette::kPanel));
  const TextStyle style = text_style(notes_text_px(layout));
  const int digit = text_size("0", style).height;
  const int line = 2 * digit;
  int x = std::max(4, digit);
  const int baseline = layout.panel_top + line;
  const std::string title = "violations:";
  draw_text(image, title, x, baseline, style, palette::kBarText);
  x += text_size(title + "  ", style).width;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const auto klass = static_cast<ViolationClass>(k);
    const std::string text = std::string(name_of(klass)) + " " + std::to_string(counts[k]);
    if (x + digit + text_size(text, style).width > layout.width) break;
    image(cv::Rect(x, baseline - digit, digit, digit)).setTo(bgr(class_colour(klass)));
    x += digit + digit / 2;
    draw_text(image, text, x, baseline, style, class_colour(klass));
    x += text_size(text + "   ", style).width;
  }
}

void draw_violation_notes(cv::Mat& image, const FrameLayout& layout,
                          const std::vector<const Violation*>& violations) {
  if (violations.empty() || layout.panel_height <= 0) return;
  std::vector<const Violation*> ordered = violations;
  std::stable_sort(ordered.begin(), ordered.end(), [](const Violation* a, const Violation* b) {
    return class_of(a->type) < class_of(b->type);
  });
  const TextStyle style = text_style(notes_text_px(layout));
  const int digit = text_size("0", style).height;
  const int line = 2 * digit;
  const int x = std::max(4, digit);
  const cv::Rect panel(0, layout.panel_top, layout.width, layout.panel_height);
  const std::size_t shown = std::min(ordered.size(), kMaxNotes);
  for (std::size_t i = 0; i < shown; ++i) {
    const int baseline = layout.panel_top + static_cast<int>(i + 2) * line;
    cv::Mat row = image(panel);
    draw_text(row, describe_violation(*ordered[i]), x, baseline - layout.panel_top, style,
              class_colour(class_of(ordered[i]->type)));
  }
  if (ordered.size() > shown) {
    const int baseline = static_cast<int>(shown + 2) * line;
    cv::Mat row = image(panel);
    draw_text(row, "and " + std::to_string(ordered.size() - shown) + " more showing now", x,
              baseline, style, palette::kBarText);
  }
}

}  // namespace mapfkc::render
