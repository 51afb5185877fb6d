#include <sys/resource.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "mapfkc/render/video.hpp"
#include "render_test_support.hpp"
#include "synthetic_plan.hpp"

using namespace mapfkc;
using namespace mapfkc::render;
using test::ScratchDir;

namespace {

VideoOptions small_options() {
  VideoOptions options;
  options.width = 320;
  options.height = 180;
  options.fit = false;  // exactly 320x180
  options.fps = 10;
  return options;
}

/// The output of a shell command, or empty if it failed.
std::string command_output(const std::string& command) {
  std::string text;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    char buffer[256];
    while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) text += buffer;
    if (::pclose(pipe) != 0) text.clear();
  }
  return text;
}

}  // namespace

TEST_CASE("a video has the expected codec, size and frame count") {
  ScratchDir dir;
  const Plan plan = test::small_plan();
  VideoOptions options = small_options();
  options.to_s = 2.0;  // 0, 0.1, ..., 2.0
  std::size_t calls = 0;
  std::size_t last_done = 0;
  const VideoStats stats = render_video(plan, nullptr, options, dir / "replay.mp4",
                                        [&](std::size_t done, std::size_t total) {
                                          ++calls;
                                          last_done = done;
                                          CHECK(total == 21);
                                        });
  CHECK(stats.frames == 21);
  CHECK(calls == 21);
  CHECK(last_done == 21);
  CHECK(stats.plan_seconds == doctest::Approx(2.0));
  CHECK(stats.codec == "avc1");
  CHECK(stats.warnings.empty());
  CHECK(stats.encode_s <= stats.wall_s);

  cv::VideoCapture capture((dir / "replay.mp4").string());
  REQUIRE(capture.isOpened());
  CHECK(capture.get(cv::CAP_PROP_FRAME_WIDTH) == 320);
  CHECK(capture.get(cv::CAP_PROP_FRAME_HEIGHT) == 180);
  CHECK(capture.get(cv::CAP_PROP_FRAME_COUNT) == 21);
  CHECK(capture.get(cv::CAP_PROP_FPS) == doctest::Approx(10.0));
  const int fourcc = static_cast<int>(capture.get(cv::CAP_PROP_FOURCC));
  const std::string codec{char(fourcc & 255), char((fourcc >> 8) & 255), char((fourcc >> 16) & 255),
                          char((fourcc >> 24) & 255)};
  CHECK((codec == "avc1" || codec == "h264" || codec == "H264"));
  int frames = 0;
  cv::Mat frame;
  while (capture.read(frame)) ++frames;
  CHECK(frames == 21);

  const std::string probe = command_output(
      "ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,width,height,nb_frames "
      "-of csv=p=0 '" +
      (dir / "replay.mp4").string() + "' 2>/dev/null");
  if (probe.empty()) {
    MESSAGE("ffprobe not available; checked with OpenCV only");
  } else {
    CHECK(probe == "h264,320,180,21\n");
  }
}

TEST_CASE("a frame of the video matches the single frame at that time") {
  ScratchDir dir;
  const Plan plan = test::small_plan();
  const Report report = test::small_report();
  VideoOptions options = small_options();
  options.speed = 4;  // frames 0.4 s of plan apart: 2.0, 2.4, 2.8
  options.from_s = 2.0;
  options.to_s = 2.8;
  options.trails_s = 2.0;
  render_video(plan, &report, options, dir / "part.mp4");
  render_frame_png(plan, &report, options, 2.4, dir / "frame.png");
  const cv::Mat single = cv::imread((dir / "frame.png").string());
  cv::VideoCapture capture((dir / "part.mp4").string());
  std::vector<test::ImageDifference> d;
  cv::Mat frame;
  while (capture.read(frame)) d.push_back(test::compare_images(frame, single));
  REQUIRE(d.size() == 3);
  INFO("mean differences " << d[0].mean << ", " << d[1].mean << ", " << d[2].mean);
  // H.264 loses a little: YUV 4:2:0 colour, quantised edges and text.
  CHECK(d[1].mean < 6.0);
  CHECK(d[1].large_fraction < 0.02);
  CHECK(d[1].mean < d[0].mean);
  CHECK(d[1].mean < d[2].mean);
}

TEST_CASE("golden frames") {
  ScratchDir dir;
  SUBCASE("the fixture with a report and trails") {
    const Plan plan = test::small_plan();
    const Report report = test::small_report();
    VideoOptions options = small_options();
    options.trails_s = 3.0;
    render_frame_png(plan, &report, options, 2.6, dir / "frame.png");
    test::check_golden(dir / "frame.png", "small_report_t2.6.png");
  }
  SUBCASE("a warehouse crowd, too small for labels") {
    const Plan plan = test::aisle_plan(map_ref_from_file(test::samples("maps/map1.map")), 40, 20.0);
    VideoOptions options = small_options();
    render_frame_png(plan, nullptr, options, 3.3, dir / "frame.png");
    test::check_golden(dir / "frame.png", "map1_aisles_t3.3.png");
  }
}

TEST_CASE("a frame is the same bytes every time, and needs no display") {
  ScratchDir dir;
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  const Plan plan = test::small_plan();
  const Report report = test::small_report();
  VideoOptions options = small_options();
  options.trails_s = 1.0;
  render_frame_png(plan, &report, options, 3.25, dir / "a.png");
  render_frame_png(plan, &report, options, 3.25, dir / "b.png");
  CHECK(test::file_bytes(dir / "a.png") == test::file_bytes(dir / "b.png"));
  options.to_s = 0.5;
  CHECK(render_video(plan, nullptr, options, dir / "v.mp4").frames == 6);
}

TEST_CASE("labels are drawn only when asked and where they fit") {
  ScratchDir dir;
  const Plan plan = test::small_plan();
  VideoOptions options;
  options.width = 640;
  options.height = 360;
  render_frame_png(plan, nullptr, options, 1.0, dir / "on.png");
  options.labels = false;
  render_frame_png(plan, nullptr, options, 1.0, dir / "off.png");
  const test::ImageDifference d = test::compare_images(cv::imread((dir / "on.png").string()),
                                                       cv::imread((dir / "off.png").string()));
  CHECK(d.large_fraction > 0.0);   // the labels differ
  CHECK(d.large_fraction < 0.01);  // and nothing else
}

TEST_CASE("bad video input is an InputError and leaves no file") {
  ScratchDir dir;
  const Plan plan = test::small_plan();
  VideoOptions options = small_options();
  test::expect_input_error([&] { render_video(plan, nullptr, options, dir / "v.avi"); }, ".mp4");
  test::expect_input_error([&] { render_frame_png(plan, nullptr, options, 1.0, dir / "f.jpg"); },
                           ".png");
  test::expect_input_error([&] { render_video(plan, nullptr, options, dir / "missing" / "v.mp4"); },
                           (dir / "missing" / "v.mp4").string());
  test::expect_input_error(
      [&] { render_frame_png(plan, nullptr, options, 1.0, dir / "missing" / "f.png"); },
      (dir / "missing" / "f.png").string());
  VideoOptions odd = options;
  odd.width = 321;
  test::expect_input_error([&] { render_video(plan, nullptr, odd, dir / "v.mp4"); }, "even");
  VideoOptions backwards = options;
  backwards.from_s = 3.0;
  backwards.to_s = 1.0;
  test::expect_input_error([&] { render_video(plan, nullptr, backwards, dir / "v.mp4"); },
                           "before");
  VideoOptions zero = options;
  zero.fps = 0;
  test::expect_input_error([&] { render_video(plan, nullptr, zero, dir / "v.mp4"); }, "fps");
  // Issue 17, item 19: this rate used to pass the check and fail inside libx264.
  VideoOptions crawl = options;
  crawl.fps = 0.001;
  test::expect_input_error([&] { render_video(plan, nullptr, crawl, dir / "v.mp4"); },
                           "between 1 and 1000 frames per second");
  VideoOptions endless = options;
  endless.speed = 1e-9;
  test::expect_input_error([&] { render_video(plan, nullptr, endless, dir / "v.mp4"); }, "frames");
  // Issue 26, item 24: the frame count in three digits, not in 300.
  endless.speed = 1e-297;
  test::expect_input_error([&] { render_video(plan, nullptr, endless, dir / "v.mp4"); },
                           "would have 1.2e+299 frames, more than");
  endless.speed = 1e-320;
  test::expect_input_error([&] { render_video(plan, nullptr, endless, dir / "v.mp4"); },
                           "would have too many frames");
  test::expect_input_error(
      [&] { render_frame_png(plan, nullptr, options, std::nan(""), dir / "f.png"); },
      "from 0 s on");
  test::expect_input_error([&] { render_frame_png(plan, nullptr, options, -0.5, dir / "f.png"); },
                           "found -0.5");
  CHECK(std::filesystem::is_empty(dir.path()));
}

TEST_CASE("a video onto a full disk fails, keeps the old file and leaves no temporary file") {
  // Issue 17, item 3: it used to exit 0 and replace the old file with an MP4
  // without its index. A file-size limit stands in for the full disk: writes
  // past it fail (EFBIG) as they do when the disk is full (ENOSPC).
  ScratchDir dir;
  const std::filesystem::path out = dir / "v.mp4";
  test::write_file(out, "the earlier, good video");
  VideoOptions options = small_options();
  options.to_s = 6.0;
  rlimit old_limit{};
  REQUIRE(::getrlimit(RLIMIT_FSIZE, &old_limit) == 0);
  rlimit small = old_limit;
  small.rlim_cur = 6000;  // bytes: the header fits, the frames do not
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
  std::string message;
  try {
    render_video(test::small_plan(), nullptr, options, out);
  } catch (const InputError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  INFO(message);
  CHECK(message.find("v.mp4") != std::string::npos);
  CHECK(message.find("File too large") != std::string::npos);  // the cause, not "no encoder"
  CHECK(test::file_bytes(out) == "the earlier, good video");
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  CHECK(files == 1);
}
