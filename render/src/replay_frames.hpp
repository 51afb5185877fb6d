// One replay frame at any plan time: the poses from the motion sampler, the
// scene drawn by GL over the background (static, or redrawn when the camera
// moves: following an agent, or a violation sheet's thumbnails), then the
// text on top. The video, the single-frame PNG and the sheet all come from
// here, so they match.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <unordered_map>
#include <vector>

#include "frame_layout.hpp"
#include "frame_overlay.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/render/video.hpp"
#include "motion_sampler.hpp"
#include "osmesa_context.hpp"
#include "scene_renderer.hpp"
#include "violation_timeline.hpp"

namespace mapfkc::render {

/// What a frame shows besides the map: the sheet's thumbnails have neither
/// status bar nor notes panel.
enum class FrameChrome { full, map_only };

/// The agents a sheet's thumbnail is about: they alone are ringed (in their
/// class's colour) and labelled, whatever else is violating at that time.
struct FrameFocus {
  std::vector<int> agents;
  ViolationClass klass = ViolationClass::contact;
};

class ReplayFrames {
 public:
  /// Keeps references to `plan` and `report` (which may be null). Owns the
  /// OSMesa context, current on the calling thread. InputError for a
  /// selected or followed id the plan does not have, or a bad region.
  ReplayFrames(const Plan& plan, const Report* report, const VideoOptions& options,
               FrameChrome chrome = FrameChrome::full);

  const FrameLayout& layout() const { return layout_; }

  /// Draws the frame at plan time `t` into `out` (BGR, the layout's size).
  /// Fastest when t increases from call to call.
  void frame(double t, cv::Mat& out);

  /// The same with the view centred on world point (x, y) (clamped to the
  /// region), whatever the options say; with `focus`, only its agents ringed.
  void frame_centred(double t, double x, double y, cv::Mat& out,
                     const std::optional<FrameFocus>& focus = std::nullopt);

  /// The layout the last frame was drawn with (the camera's place).
  const FrameLayout& last_layout() const { return drawn_; }

 private:
  void draw(double t, const std::vector<AgentPose>& poses, cv::Mat& out);
  void move_camera(const FrameLayout& layout);
  void collect_disks(const std::vector<AgentPose>& poses);
  void collect_trails(const std::vector<AgentPose>& poses, double t);
  void mark_violators(const std::vector<const Violation*>& showing,
                      const std::vector<AgentPose>& poses);
  void draw_labels(const std::vector<AgentPose>& poses, cv::Mat& out) const;
  std::size_t index_of(int id, const char* what) const;

  const Plan& plan_;
  VideoOptions options_;
  FrameChrome chrome_;
  CellRegion region_;
  FrameLayout layout_;  // the initial camera
  FrameLayout drawn_;   // the camera of the last frame
  double v_max_ = 1.0;  // colour scale top, m/s
  std::vector<AgentLabel> labels_;
  MotionSampler sampler_;
  ViolationTimeline timeline_;
  OsmesaContext context_;
  std::unique_ptr<SceneRenderer> scene_;
  cv::Mat chrome_background_;  // the frame without the map: bar, panel, surround
  std::unordered_map<int, std::size_t> index_of_id_;  // id → plan index
  std::optional<std::size_t> followed_;               // plan index
  std::vector<std::uint8_t> selected_;                // per plan index; empty = no selection
  // Per-frame scratch, kept to avoid allocations.
  std::vector<std::uint8_t> ring_;         // per plan index: 0 or 1 + the most severe class showing
  std::vector<std::uint8_t> prefer_left_;  // per plan index: its outside label goes left
  std::optional<FrameFocus> focus_;        // during frame_centred() with a focus
  std::vector<DiskInstance> disks_;
  std::vector<TrailSegment> trails_;
  std::vector<TrailPoint> trail_points_;
  cv::Mat background_;
  // For a moving camera: the whole map drawn once at the frame's scale, its
  // corner at pixel (0, 0), cropped per frame (cameras move by whole pixels).
  // Empty when too large; then each frame draws its view.
  cv::Mat whole_map_;
};

}  // namespace mapfkc::render
