// One replay frame at any plan time: the poses from the motion sampler, the
// scene drawn by GL over the static background, then the text on top. The
// video and the single-frame PNG both come from here, so they match.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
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

class ReplayFrames {
 public:
  /// Keeps references to `plan` and `report` (which may be null). Owns the
  /// OSMesa context, current on the calling thread.
  ReplayFrames(const Plan& plan, const Report* report, const VideoOptions& options);

  /// Draws the frame at plan time `t` into `out` (BGR, the options' size).
  /// Fastest when t increases from call to call.
  void frame(double t, cv::Mat& out);

 private:
  void collect_disks(const std::vector<AgentPose>& poses);
  void collect_trails(const std::vector<AgentPose>& poses, double t);
  void mark_violators(const std::vector<const Violation*>& showing);

  const Plan& plan_;
  VideoOptions options_;
  FrameLayout layout_;
  double v_max_ = 1.0;  // colour scale top, m/s
  std::vector<AgentLabel> labels_;
  MotionSampler sampler_;
  ViolationTimeline timeline_;
  OsmesaContext context_;
  std::unique_ptr<SceneRenderer> scene_;
  std::unordered_map<int, std::size_t> index_of_id_;  // id → plan index
  // Per-frame scratch, kept to avoid allocations.
  std::vector<std::uint8_t> in_violation_;
  std::vector<DiskInstance> disks_;
  std::vector<TrailSegment> trails_;
  std::vector<TrailPoint> trail_points_;
};

}  // namespace mapfkc::render
