#include "review_pictures.hpp"

#include "mapfkc/render/chart.hpp"
#include "mapfkc/render/heatmap.hpp"
#include "mapfkc/render/sheet.hpp"
#include "mapfkc/render/video.hpp"

namespace mapfkc::cli {
namespace {

constexpr const char* kVideo = "replay.mp4";
constexpr const char* kChart = "chart.png";
constexpr const char* kSheet = "sheet.png";
constexpr const char* kHeatmap = "heatmap.png";

render::VideoOptions video_options(const ReviewPictureSettings& settings) {
  render::VideoOptions video;
  video.width = settings.width;
  video.height = settings.height;
  video.fps = settings.fps;
  video.speed = settings.speed;
  return video;
}

}  // namespace

void check_review_pictures(const ReviewPictureSettings& settings) {
  render::check_video_options(video_options(settings));
}

ReviewPictureStats draw_review_pictures(const Plan& plan, const Report& report,
                                        const ReviewPictureSettings& settings,
                                        const std::filesystem::path& folder,
                                        review::ReviewPageAssets& assets) {
  ReviewPictureStats stats;
  if (plan.agents.empty()) {
    // Nothing moves and nothing can be charted; the page says so.
    assets.pictures_missing = "the plan has no agents";
    return stats;
  }
  const render::VideoOptions video = video_options(settings);
  // The video first: its checks that need the plan (the frame count) come
  // before the other pictures' work.
  if (settings.video) {
    const render::VideoStats drawn = render::render_video(plan, &report, video, folder / kVideo);
    stats.video_frames = drawn.frames;
    stats.video_codec = drawn.codec;
    stats.video_wall_s = drawn.wall_s;
    stats.warnings = drawn.warnings;
    assets.video = kVideo;
    assets.video_from_s = video.from_s.value_or(0.0);
    assets.video_speed = video.speed;
  }
  stats.chart_agents = render::render_chart(plan, &report, {}, folder / kChart).agents.size();
  const SheetInfo sheet = render::render_violation_sheet(plan, report, {}, folder / kSheet);
  assets.heatmap_info = render::render_heatmap(plan, {}, folder / kHeatmap);
  assets.chart = kChart;
  assets.heatmap = kHeatmap;
  if (!report.violations.empty()) {
    assets.sheet = kSheet;
    assets.sheet_info = sheet;
  }
  return stats;
}

}  // namespace mapfkc::cli
