#include "replay_frames.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "grid_raster.hpp"
#include "subpixel.hpp"

namespace mapfkc::render {
namespace {

constexpr float kTrailAlpha = 0.6f;  // opacity at the agent, fading to 0 at the trail's end

double top_speed(const Plan& plan) {
  double v_max = plan.model.v_max;
  for (const PlanAgent& agent : plan.agents) v_max = std::max(v_max, plan.model_of(agent).v_max);
  return v_max > 0.0 ? v_max : 1.0;
}

cv::Mat static_background(const Plan& plan, const FrameLayout& layout, double v_max) {
  cv::Mat image(layout.height, layout.width, CV_8UC3, bgr(palette::kOutside));
  draw_grid(plan.map.grid, layout, image);
  draw_goals(plan, layout, image);
  draw_status_bar(image, layout, v_max);
  return image;
}

}  // namespace

ReplayFrames::ReplayFrames(const Plan& plan, const Report* report, const VideoOptions& options)
    : plan_(plan),
      options_(options),
      layout_(layout_frame(plan.map.grid, options.width, options.height)),
      v_max_(top_speed(plan)),
      sampler_(plan),
      // An instantaneous violation stays on screen for one second of video.
      timeline_(report, plan, options.speed),
      in_violation_(plan.agents.size(), 0) {
  scene_ = std::make_unique<SceneRenderer>(static_background(plan, layout_, v_max_));
  for (std::size_t i = 0; i < plan.agents.size(); ++i) {
    index_of_id_.emplace(plan.agents[i].id, i);
    const double radius_px = plan.model_of(plan.agents[i]).radius_m * layout_.scale;
    labels_.push_back(options.labels ? fit_label(plan.agents[i].id, radius_px) : AgentLabel{});
  }
}

void ReplayFrames::frame(double t, cv::Mat& out) {
  context_.make_current();  // in case another renderer's context was made current since
  const std::vector<AgentPose>& poses = sampler_.sample(t);
  const std::vector<const Violation*>& showing = timeline_.at(t);
  mark_violators(showing);
  collect_disks(poses);
  collect_trails(poses, t);
  const double trail_half_width = std::max(0.75, 0.15 * plan_.model.radius_m * layout_.scale);
  scene_->draw(trails_, static_cast<float>(trail_half_width), disks_, out);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!poses[i].present || !labels_[i].fits) continue;
    const Rgb fill = speed_colour(poses[i].v / v_max_);
    draw_label(out, labels_[i], layout_.px(poses[i].x), layout_.py(poses[i].y), fill);
  }
  draw_violation_notes(out, layout_, showing);
  draw_status_text(out, layout_, t, options_.speed);
}

void ReplayFrames::mark_violators(const std::vector<const Violation*>& showing) {
  std::fill(in_violation_.begin(), in_violation_.end(), 0);
  for (const Violation* v : showing) {
    for (int id : v->agents) {
      const auto found = index_of_id_.find(id);
      if (found != index_of_id_.end()) in_violation_[found->second] = 1;
    }
  }
}

void ReplayFrames::collect_disks(const std::vector<AgentPose>& poses) {
  disks_.clear();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const AgentPose& pose = poses[i];
    if (!pose.present) continue;
    const Rgb fill = speed_colour(pose.v / v_max_);
    DiskInstance disk;
    disk.x = static_cast<float>(layout_.px(pose.x));
    disk.y = static_cast<float>(layout_.py(pose.y));
    disk.radius = static_cast<float>(plan_.model_of(plan_.agents[i]).radius_m * layout_.scale);
    disk.heading_rad = static_cast<float>(pose.heading_deg * std::numbers::pi / 180.0);
    disk.r = fill.r / 255.0f;
    disk.g = fill.g / 255.0f;
    disk.b = fill.b / 255.0f;
    disk.ring = in_violation_[i] ? 1.0f : 0.0f;
    disks_.push_back(disk);
  }
}

void ReplayFrames::collect_trails(const std::vector<AgentPose>& poses, double t) {
  trails_.clear();
  if (!(options_.trails_s > 0.0)) return;
  const double length = options_.trails_s;
  auto alpha = [&](double when) {
    return static_cast<float>(kTrailAlpha * std::clamp(1.0 - (t - when) / length, 0.0, 1.0));
  };
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!poses[i].present) continue;
    sampler_.trail(i, t - length, trail_points_);
    for (std::size_t k = 0; k + 1 < trail_points_.size(); ++k) {
      const TrailPoint& a = trail_points_[k];
      const TrailPoint& b = trail_points_[k + 1];
      if (a.x == b.x && a.y == b.y) continue;
      trails_.push_back({static_cast<float>(layout_.px(a.x)), static_cast<float>(layout_.py(a.y)),
                         static_cast<float>(layout_.px(b.x)), static_cast<float>(layout_.py(b.y)),
                         alpha(a.t), alpha(b.t)});
    }
  }
}

}  // namespace mapfkc::render
