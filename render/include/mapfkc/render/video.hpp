// Replay videos and single frames of a plan, drawn headless through OSMesa
// (offscreen OpenGL, no display) and encoded as H.264 in MP4 by OpenCV.
// Agents are drawn at their exact continuous-time positions (formats.md, "Plan").
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"

namespace mapfkc::render {

/// A rectangle of cells, corners included: x0 <= x1, y0 <= y1.
struct CellRegion {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct VideoOptions {
  int width = 1280;  // px; with `fit`, the largest width the frame may take
  int height = 720;  // px; with `fit`, the largest height
  // Framing. With `fit` the frame takes the shown area's aspect ratio (no
  // empty bands) within width × height, rounded to even sides for H.264;
  // without it the frame is exactly width × height and the area is centred.
  bool fit = true;
  std::optional<int> cell_px;        // px per cell instead of the fitted scale
  std::optional<CellRegion> region;  // the cells shown (default the whole map)
  std::optional<int> follow;         // agent id kept centred, the view clamped to the region
  std::vector<int> agents;           // selected ids: highlighted, labelled, trailed; others dimmed
  double fps = 30;                   // video frames per second
  double speed = 1;                  // plan seconds per video second
  std::optional<double> from_s;      // first plan time shown; default 0
  std::optional<double> to_s;        // last plan time shown; default the plan's end
  bool labels = true;                // id labels where they fit inside the disks
  bool goal_labels = false;          // each goal mark names its agent (`--goals labelled`)
  double trails_s = 0;               // length of the trail behind each agent, plan s; 0 = none
};

struct FrameSize {
  int width = 0, height = 0;  // px
};

struct VideoStats {
  std::size_t frames = 0;
  double plan_seconds = 0;  // plan time covered
  double wall_s = 0;        // the whole call
  double encode_s =
      0;           // of which spent in calls to the encoder (its threads also overlap the drawing)
  FrameSize size;  // of the frames (see VideoOptions::fit)
  std::string codec;  // "avc1" (H.264) or "mp4v" (MPEG-4 Part 2)
  std::vector<std::string> warnings;
};

/// InputError for options render_video would refuse (size, fps, speed, …),
/// so that a caller can check them before long work.
void check_video_options(const VideoOptions& options);

/// Writes an MP4 replay of `plan` to `out` (which must end in .mp4). With a
/// `report`, agents in a violation get a ring coloured by the violation's
/// class while it lasts, and a notes panel below the map (never over it)
/// lists the violations showing, most severe first, with counts per class. Frames are encoded as
/// they are drawn. InputError for bad options or an unwritable `out`; a failure leaves no file at
/// `out`. `progress` is called after each frame.
VideoStats render_video(
    const Plan& plan, const Report* report, const VideoOptions& options,
    const std::filesystem::path& out,
    const std::function<void(std::size_t done, std::size_t total)>& progress = {});

/// Writes the frame at plan time `t` as a PNG (`out` must end in .png); the
/// same pixels as the video's frame at `t`, before compression. Byte-identical
/// for the same input. `from_s`/`to_s` are not used. Returns the frame's size.
FrameSize render_frame_png(const Plan& plan, const Report* report, const VideoOptions& options,
                           double t, const std::filesystem::path& out);

}  // namespace mapfkc::render
