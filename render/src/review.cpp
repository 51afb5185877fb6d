#include "mapfkc/render/review.hpp"

#include <system_error>

#include "mapfkc/format/file_io.hpp"
#include "mapfkc/format/input_error.hpp"
#include "mapfkc/render/review_page.hpp"

namespace mapfkc::render {
namespace fs = std::filesystem;

namespace {

constexpr const char* kVideo = "replay.mp4";
constexpr const char* kChart = "chart.png";
constexpr const char* kReport = "report.json";
constexpr const char* kSheet = "sheet.png";
constexpr const char* kHeatmap = "heatmap.png";
constexpr const char* kIndex = "index.html";

void make_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec))
    throw InputError(
        dir.string(), "",
        "cannot create the output folder" + (ec ? ": " + ec.message() : std::string()));
  check_output_path(dir / kIndex);
}

}  // namespace

ReviewFiles write_review(const Plan& plan, const Report& report, const ReviewOptions& options,
                         const fs::path& dir,
                         const std::function<void(std::size_t, std::size_t)>& progress) {
  make_folder(dir);
  ReviewFiles files;
  write_report(report, dir / kReport);
  files.chart = render_chart(plan, &report, options.chart, dir / kChart);
  files.sheet = render_violation_sheet(plan, report, options.sheet, dir / kSheet);
  files.heatmap = render_heatmap(plan, options.heatmap, dir / kHeatmap);
  if (options.write_video)
    files.video = render_video(plan, &report, options.video, dir / kVideo, progress);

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
  files.index = dir / kIndex;
  write_text_file_atomic(files.index, format_review_page(plan, report, assets));
  return files;
}

}  // namespace mapfkc::render
