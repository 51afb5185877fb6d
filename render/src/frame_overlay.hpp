// The text and legend of a replay frame, drawn with OpenCV onto the image
// read back from GL: the status bar (plan time, playback speed, the speed
// colour legend), agents' id labels, and the notes panel of violations
// below the map (its legend: the classes' colours with their counts).
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "frame_layout.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "text_drawing.hpp"

namespace mapfkc::render {

/// Paints the status bar's fixed part (background and speed legend, 0 to
/// `v_max`) into the static background image.
void draw_status_bar(cv::Mat& image, const FrameLayout& layout, double v_max);

/// Writes the plan time and the playback speed at the left of the bar.
void draw_status_text(cv::Mat& image, const FrameLayout& layout, double t, double speed);

/// An id label that fits inside a disk of a given radius, or none.
struct AgentLabel {
  std::string text;
  TextStyle style;
  bool fits = false;
};
AgentLabel fit_label(int id, double radius_px);

/// The label centred on a disk at (x, y), black or white against `fill`.
void draw_label(cv::Mat& image, const AgentLabel& label, double x, double y, Rgb fill);

/// An id label beside a disk of radius `radius_px` at (x, y), on a dark
/// box, for agents whose label does not fit inside but must be named
/// (selected, followed, or in a violation showing). The box goes right of
/// the disk (left first when `prefer_left`), else on the other side, below
/// or above: the first place inside the view.
void draw_label_beside(cv::Mat& image, const std::string& text, double x, double y,
                       double radius_px, const FrameLayout& layout, bool prefer_left = false);

/// The followed agent's mark (`--follow`): a white ring with a dark edge
/// just outside its disk, unlike any class's ring.
void draw_follow_mark(cv::Mat& image, double x, double y, double radius_px,
                      const FrameLayout& layout);

/// Each goal's agent id beside its mark (`--goals labelled`), drawn into a
/// background at the layout's scale; nothing where a cell is too small for text.
void draw_goal_labels(const Plan& plan, const FrameLayout& layout, cv::Mat& image);

/// Paints the notes panel's fixed part into the static background: its
/// background and the legend line, each class's colour with its count.
void draw_notes_panel(cv::Mat& image, const FrameLayout& layout, const ClassCounts& counts);

/// The lines describing the violations showing, in the panel, most severe
/// class first (then in the report's order), each in its class's colour.
void draw_violation_notes(cv::Mat& image, const FrameLayout& layout,
                          const std::vector<const Violation*>& violations);

}  // namespace mapfkc::render
