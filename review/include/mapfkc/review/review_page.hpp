// The review page of a plan: one static HTML page with the verdict, a
// summary, an interactive replay drawn in the page from the plan's states,
// the violation table and the replay video, chart, violation sheet and
// heatmap beside it. Pure text: the images and the video are files the
// caller wrote beside the page, named here.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "mapfkc/format/picture_info.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"

namespace mapfkc::review {

/// The files beside index.html that the page shows, by name relative to it;
/// an empty name leaves its section out.
struct ReviewPageAssets {
  std::string title;        // the heading: e.g. the plan's file name
  std::string video;        // the replay video (MP4, H.264)
  double video_from_s = 0;  // plan time at the video's first frame
  double video_speed = 1;   // plan seconds per video second
  double lead_s = 3;        // plan seconds of run-up shown before a clicked violation
  std::string chart;        // the velocity chart (PNG)
  std::string heatmap;      // the occupancy heatmap (PNG)
  HeatmapInfo heatmap_info;
  std::string sheet;                     // the violation sheet (PNG)
  SheetInfo sheet_info;                  // its thumbnails: each links to its violation's row
  std::string report_file;               // the report JSON, linked for download
  std::size_t report_file_per_type = 0;  // it lists the first this many of each type (0: all)
  /// Why the page has no pictures (e.g. a build without the drawing
  /// module), said on the page; empty when they were drawn.
  std::string pictures_missing;
  /// Table rows per violation type (0: all): a report of half a million
  /// violations stays a page a browser opens. Where a type has more, the
  /// rows are spread evenly over its violations in time, so that they cover
  /// the whole plan; the timeline above the table counts every one.
  std::size_t rows_per_type = 500;
};

/// The page's bytes: the same for the same input (no time stamps, no
/// absolute paths). Its CSS and script are inside; it fetches nothing but
/// the named assets, so it opens from file:// and from a CI artifact alike.
std::string format_review_page(const Plan& plan, const Report& report,
                               const ReviewPageAssets& assets);

}  // namespace mapfkc::review
