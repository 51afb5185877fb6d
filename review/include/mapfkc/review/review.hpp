// A review folder: index.html and everything it shows, written side by side
// so that the folder opens from file:// or as a CI artifact. The page, its
// replay and the report are this part's; the pictures (video, chart, sheet,
// heatmap) are drawn by whoever can draw, into the folder, before the page is
// written (review/ itself needs no OpenGL or OpenCV).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/review/review_page.hpp"

namespace mapfkc::review {

/// Plans with more agents than this get no video by default (`report
/// --video on|off` decides): the page's own replay shows them, and a video of
/// a thousand agents takes minutes to encode and cannot name a dot.
inline constexpr std::size_t kVideoByDefaultMaxAgents = 200;

/// The names of the files in a review folder.
inline constexpr const char* kIndexFile = "index.html";
inline constexpr const char* kReportFile = "report.json";

struct ReviewOptions {
  std::string title;  // the page's heading, e.g. the plan's file name
  double lead_s = 3;  // run-up shown before a clicked violation, plan s
  /// DIR/report.json lists the first this many violations of each type
  /// (0: all the report given lists). The page itself draws on every one
  /// the report given lists: its rows and its timeline cover the whole plan.
  std::size_t report_file_per_type = 0;
};

/// Draws the pictures into `folder` (the review's temporary folder, so that
/// they are replaced with the page or not at all) and names them, with what
/// the page shows of them, in `assets`; or says in
/// `assets.pictures_missing` why there are none.
using DrawPictures =
    std::function<void(const std::filesystem::path& folder, ReviewPageAssets& assets)>;

/// Writes DIR/index.html and DIR/report.json, and whatever `draw` adds
/// (creating DIR if needed). The folder is replaced whole or not at all:
/// everything is written into a temporary sibling folder that then takes
/// DIR's place, so a failure leaves DIR as it was. DIR must be new, empty or
/// an earlier review (regular files, index.html or report.json among them):
/// no folder of other files is ever replaced. The same input gives the same
/// bytes. InputError for an unwritable DIR. Returns DIR/index.html.
std::filesystem::path write_review(const Plan& plan, const Report& report,
                                   const ReviewOptions& options, const std::filesystem::path& dir,
                                   const DrawPictures& draw);

}  // namespace mapfkc::review
