// A review folder (issue 15): index.html and everything it shows, written
// side by side so that the folder opens from file:// or as a CI artifact:
// the replay video, the velocity chart, the violation sheet, the heatmap and
// the report the page was made from.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/render/chart.hpp"
#include "mapfkc/render/heatmap.hpp"
#include "mapfkc/render/sheet.hpp"
#include "mapfkc/render/video.hpp"

namespace mapfkc::render {

/// Plans with more agents than this get no video by default (`report
/// --video on|off` decides): the page's own replay shows them, and a video of
/// a thousand agents takes minutes to encode and cannot name a dot.
inline constexpr std::size_t kVideoByDefaultMaxAgents = 200;

struct ReviewOptions {
  std::string title;        // the page's heading, e.g. the plan's file name
  bool write_video = true;  // replay.mp4 beside the page's own replay
  VideoOptions video;       // the video (its report rings are drawn too)
  ChartOptions chart;       // the velocity chart
  SheetOptions sheet;       // the violation sheet
  HeatmapOptions heatmap;   // the occupancy heatmap
  double lead_s = 3;        // run-up shown before a clicked violation, plan s
};

/// What was written, for the caller's summary.
struct ReviewFiles {
  std::filesystem::path index;  // DIR/index.html
  VideoStats video;
  ChartInfo chart;
  SheetInfo sheet;
  HeatmapInfo heatmap;
};

/// Writes DIR/index.html, DIR/replay.mp4 (if `write_video`), DIR/chart.png, DIR/sheet.png,
/// DIR/heatmap.png and DIR/report.json (creating DIR if needed); a report
/// without violations has its sheet written but not shown. The folder is replaced whole or not
/// at all: everything is written into a temporary sibling folder that then takes DIR's place, so
/// a failure leaves DIR as it was. DIR must be new, empty or an earlier review (regular files,
/// index.html or report.json among them): no folder of other files is ever replaced. The same
/// input gives the same bytes. InputError for bad options or an unwritable DIR. `progress`
/// follows the video's frames.
ReviewFiles write_review(
    const Plan& plan, const Report& report, const ReviewOptions& options,
    const std::filesystem::path& dir,
    const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace mapfkc::render
