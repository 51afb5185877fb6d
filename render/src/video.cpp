#include "mapfkc/render/video.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/base/significant_digits.hpp"
#include "motion_sampler.hpp"
#include "output_file.hpp"
#include "replay_frames.hpp"
#include "video_encoder.hpp"

namespace mapfkc::render {
namespace {

constexpr int kMinSide = 16;        // px
constexpr int kMaxSide = 8192;      // px
constexpr double kMaxFrames = 1e6;  // over nine hours at 30 fps
const std::string kOptions = "render options";

void check_options(const VideoOptions& o) {
  if (o.cell_px && (*o.cell_px < 1 || *o.cell_px > 512)) {
    throw InputError(kOptions, "cell_px", "must be between 1 and 512 px a cell");
  }
  if (o.width < kMinSide || o.height < kMinSide || o.width > kMaxSide || o.height > kMaxSide) {
    throw InputError(kOptions, "size",
                     "must be between 16 and 8192 px a side, found " + std::to_string(o.width) +
                         "x" + std::to_string(o.height));
  }
  // Below one frame a second FFmpeg cannot set the encoder's time base for
  // some rates (0.001 fails inside libx264), and such a video shows nothing.
  if (!std::isfinite(o.fps) || o.fps < 1 || o.fps > 1000) {
    throw InputError(kOptions, "fps", "must be between 1 and 1000 frames per second");
  }
  if (!std::isfinite(o.speed) || o.speed <= 0) {
    throw InputError(kOptions, "speed", "must be a positive number");
  }
  if (!std::isfinite(o.trails_s) || o.trails_s < 0) {
    throw InputError(kOptions, "trails", "must be a non-negative number of seconds");
  }
  if ((o.from_s && !std::isfinite(*o.from_s)) || (o.to_s && !std::isfinite(*o.to_s))) {
    throw InputError(kOptions, "from/to", "must be finite times");
  }
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void check_video_options(const VideoOptions& options) {
  check_options(options);
  if (!options.fit && (options.width % 2 != 0 || options.height % 2 != 0)) {
    throw InputError(kOptions, "size",
                     "H.264 needs an even width and height, found " +
                         std::to_string(options.width) + "x" + std::to_string(options.height));
  }
}

VideoStats render_video(const Plan& plan, const Report* report, const VideoOptions& options,
                        const std::filesystem::path& out,
                        const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  check_video_options(options);
  if (!has_extension(out, ".mp4"))
    throw InputError(out.string(), "", "a video must be an .mp4 file");
  const double from = options.from_s.value_or(0.0);
  const double to = options.to_s.value_or(std::max(from, plan_end_s(plan)));
  if (to < from) throw InputError(kOptions, "to", "must not be before from");
  const double step = options.speed / options.fps;  // plan seconds per frame
  const double count = std::floor((to - from) / step + 1e-9) + 1;
  if (count > kMaxFrames) {
    // Three significant digits: a tiny speed asks for 1e+300 frames, which
    // std::to_string writes out in 300 digits.
    const std::string frames_text =
        std::isfinite(count) ? significant_digits(count, 3) : "too many";
    throw InputError(kOptions, "speed",
                     "the video would have " + frames_text +
                         " frames, more than the limit of 1000000: raise the "
                         "speed or shorten the time range");
  }
  const auto frames = static_cast<std::size_t>(count);

  VideoStats stats;
  TemporaryOutput temporary(out);
  ReplayFrames replay(plan, report, options);
  stats.size = {replay.layout().width, replay.layout().height};
  VideoEncoder encoder(temporary.path(), out, {stats.size.width, stats.size.height}, options.fps,
                       stats.warnings);
  cv::Mat frame;
  for (std::size_t i = 0; i < frames; ++i) {
    replay.frame(from + static_cast<double>(i) * step, frame);
    encoder.write(frame);
    if (progress) progress(i + 1, frames);
  }
  encoder.close();
  temporary.commit();

  stats.frames = frames;
  stats.plan_seconds = to - from;
  stats.codec = encoder.codec();
  stats.encode_s = encoder.encode_s();
  stats.wall_s = seconds_since(start);
  return stats;
}

FrameSize render_frame_png(const Plan& plan, const Report* report, const VideoOptions& options,
                           double t, const std::filesystem::path& out) {
  check_options(options);
  if (!std::isfinite(t) || t < 0.0) {
    throw InputError(kOptions, "at",
                     "must be a time from 0 s on (plans start at 0), found " + message_number(t));
  }
  if (!has_extension(out, ".png"))
    throw InputError(out.string(), "", "a frame must be a .png file");
  TemporaryOutput temporary(out);  // checks the folder before the work
  ReplayFrames replay(plan, report, options);
  cv::Mat frame;
  replay.frame(t, frame);
  write_png(frame, temporary.path(), out);
  temporary.commit();
  return {frame.cols, frame.rows};
}

}  // namespace mapfkc::render
