// The pictures beside a review page (the replay video, the velocity chart,
// the violation sheet and the heatmap), drawn by the drawing module into the
// review's folder. `report` runs in the binary and asks the module for them
// (draw_module.hpp); `demo`, inside the module, draws them directly. Plain
// types only: the binary never sees the renderer's headers.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/review/review_page.hpp"

namespace mapfkc::cli {

struct ReviewPictureSettings {
  int width = 1280, height = 720;  // the video's frame, px
  double fps = 30;                 // video frames per second
  double speed = 1;                // plan seconds per video second
  bool video = true;               // replay.mp4 beside the page's own replay
};

struct ReviewPictureStats {
  std::size_t video_frames = 0;
  std::string video_codec;
  double video_wall_s = 0;
  std::vector<std::string> warnings;  // the video's
  std::size_t chart_agents = 0;
};

/// InputError for settings the video would refuse: checked before any work.
void check_review_pictures(const ReviewPictureSettings& settings);

/// Draws the pictures into `folder` and names them in `assets`. The sheet is
/// drawn always but shown only when the report has violations.
ReviewPictureStats draw_review_pictures(const Plan& plan, const Report& report,
                                        const ReviewPictureSettings& settings,
                                        const std::filesystem::path& folder,
                                        review::ReviewPageAssets& assets);

}  // namespace mapfkc::cli
