#include "mapfkc/render/review.hpp"

#include <system_error>

#include "mapfkc/format/file_io.hpp"
#include "mapfkc/format/input_error.hpp"
#include "mapfkc/render/review_page.hpp"
#include "output_folder.hpp"

namespace mapfkc::render {
namespace fs = std::filesystem;

namespace {

constexpr const char* kVideo = "replay.mp4";
constexpr const char* kChart = "chart.png";
constexpr const char* kReport = "report.json";
constexpr const char* kSheet = "sheet.png";
constexpr const char* kHeatmap = "heatmap.png";
constexpr const char* kIndex = "index.html";

}  // namespace

ReviewFiles write_review(const Plan& plan, const Report& report, const ReviewOptions& options,
                         const fs::path& out_dir,
                         const std::function<void(std::size_t, std::size_t)>& progress) {
  check_video_options(options.video);  // before any work
  // Written into a sibling folder that then takes out_dir's place: a failure
  // anywhere below leaves out_dir as it was.
  TemporaryFolder folder(out_dir, {kIndex, kReport});
  const fs::path& dir = folder.path();
  ReviewFiles files;
  write_report(report, dir / kReport);
  // The video first: its checks that need the plan (the frame count) come
  // before the other pictures' work.
  if (options.write_video)
    files.video = render_video(plan, &report, options.video, dir / kVideo, progress);
  files.chart = render_chart(plan, &report, options.chart, dir / kChart);
  files.sheet = render_violation_sheet(plan, report, options.sheet, dir / kSheet);
  files.heatmap = render_heatmap(plan, options.heatmap, dir / kHeatmap);

  ReviewPageAssets assets;
  assets.title = options.title;
  if (options.write_video) assets.video = kVideo;
  assets.video_from_s = options.video.from_s.value_or(0.0);
  assets.video_speed = options.video.speed;
  assets.lead_s = options.lead_s;
  assets.chart = kChart;
  assets.heatmap = kHeatmap;
  assets.heatmap_info = files.heatmap;
  if (!report.violations.empty()) {
    assets.sheet = kSheet;
    assets.sheet_info = files.sheet;
  }
  assets.report_file = kReport;
  write_text_file_atomic(dir / kIndex, format_review_page(plan, report, assets));
  folder.commit();
  files.index = out_dir / kIndex;
  return files;
}

}  // namespace mapfkc::render
