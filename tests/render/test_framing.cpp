// Framing of replay frames (render/src/frame_layout.hpp, replay_frames.hpp):
// the fitted frame, regions, the notes panel beside the map, following an
// agent, selections; golden frames of each.
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "frame_layout.hpp"
#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/render/video.hpp"
#include "render_test_support.hpp"
#include "replay_frames.hpp"
#include "subpixel.hpp"
#include "synthetic_plan.hpp"

using namespace mapfkc;
using namespace mapfkc::render;
using test::ScratchDir;

namespace {

Plan map3_plan() {
  return test::aisle_plan(map_ref_from_file(test::samples("maps/map3.map")), 300, 20.0);
}

/// One agent that drives east along row 3 of the small map, stops at x = 6,
/// turns in place to face north, then waits.
Plan turning_plan() {
  Plan plan = test::small_plan();
  PlanAgent agent;
  agent.id = 50;
  agent.goal = {6, 3};
  agent.states = {
      {0, 1, 3, 0, 0}, {2.5, 3.5, 3, 0, 2}, {5, 6, 3, 0, 0}, {6, 6, 3, 270, 0}, {12, 6, 3, 270, 0}};
  plan.agents = {agent};
  return plan;
}

bool overlaps(const FrameLayout& l) {
  const bool rows_apart = l.view_top + l.view_height <= l.panel_top;
  return l.panel_height > 0 && !rows_apart;
}

/// A report of ten long notes about an agent the plan does not have: they
/// show, but ring nobody.
Report notes_only_report() {
  Report report;
  report.valid = false;
  for (int k = 0; k < 10; ++k) {
    Violation v;
    v.type = k % 2 == 0 ? ViolationType::collision : ViolationType::speed;
    v.agents = {900 + k, 950};
    v.t = 0.5;
    v.t_end = 5.0;
    v.detail = std::string(200, 'x');
    report.violations.push_back(v);
  }
  return report;
}

}  // namespace

TEST_CASE("the fitted frame takes the map's aspect ratio, with even sides") {
  const Plan plan = map3_plan();  // 352 x 66 cells
  VideoOptions options;
  options.width = 1920;
  options.height = 1080;
  const FrameLayout l = layout_frame(plan.map.grid, options, false);
  CHECK(l.width % 2 == 0);
  CHECK(l.height % 2 == 0);
  CHECK(l.width <= 1920);
  CHECK(l.height <= 1080);
  CHECK(l.view_width == doctest::Approx(352 * l.scale).epsilon(0.01));
  CHECK(l.view_height == doctest::Approx(66 * l.scale).epsilon(0.01));
  // No empty bands: besides the bar, only a thin margin is not map.
  CHECK(l.height - l.bar_height - l.view_height <= 0.021 * 1080 + 2);  // the margins
  CHECK(l.scale > 5.0);  // was 1.8 px a cell in a 1280x720 frame with bands

  options.cell_px = 3;
  const FrameLayout fixed = layout_frame(plan.map.grid, options, false);
  CHECK(fixed.scale == 3.0);
  CHECK(fixed.view_width == 352 * 3);
  options.cell_px = 40;  // 14080 px wide
  test::expect_input_error([&] { layout_frame(plan.map.grid, options, false); }, "8192");
}

TEST_CASE("a region is checked and framed alone") {
  const Plan plan = map3_plan();
  VideoOptions options;
  options.region = CellRegion{100, 10, 139, 29};  // 40 x 20 cells
  const FrameLayout l = layout_frame(plan.map.grid, options, false);
  CHECK(l.view_width == doctest::Approx(2.0 * l.view_height).epsilon(0.02));
  CHECK(std::abs(l.px(100 - 0.5) - l.view_left) <= 0.5);  // to whole pixels
  CHECK(std::abs(l.py(10 - 0.5) - l.view_top) <= 0.5);
  options.region = CellRegion{10, 0, 5, 3};
  test::expect_input_error([&] { layout_frame(plan.map.grid, options, false); }, "region");
  options.region = CellRegion{0, 0, 352, 10};
  test::expect_input_error([&] { layout_frame(plan.map.grid, options, false); }, "351,65");
}

TEST_CASE("the notes panel never overlaps the map") {
  const Plan plan = map3_plan();
  const Grid& grid = plan.map.grid;
  for (const auto& [w, h] : {std::pair{1920, 1080}, {1280, 720}, {320, 180}, {200, 900}}) {
    for (bool fit : {true, false}) {
      VideoOptions options;
      options.width = w;
      options.height = h;
      options.fit = fit;
      CAPTURE(w);
      CAPTURE(h);
      CAPTURE(fit);
      CHECK_FALSE(overlaps(layout_frame(grid, options, true)));
      options.follow = 0;
      CHECK_FALSE(overlaps(layout_frame(grid, options, true)));
      options.follow.reset();
      options.region = CellRegion{0, 0, 20, 65};
      CHECK_FALSE(overlaps(layout_frame(grid, options, true)));
    }
  }
  // And in pixels: ten long notes leave the map's pixels as they are without them.
  const Report report = notes_only_report();
  VideoOptions options;
  options.width = 640;
  options.height = 360;
  ReplayFrames with_notes(plan, &report, options);
  ReplayFrames without(plan, nullptr, options);
  const FrameLayout a = with_notes.layout();
  const FrameLayout b = without.layout();
  REQUIRE(a.view_width == b.view_width);
  REQUIRE(a.view_height == b.view_height);
  cv::Mat frame_a, frame_b;
  with_notes.frame(2.0, frame_a);
  without.frame(2.0, frame_b);
  const cv::Mat view_a = frame_a(cv::Rect(a.view_left, a.view_top, a.view_width, a.view_height));
  const cv::Mat view_b = frame_b(cv::Rect(b.view_left, b.view_top, b.view_width, b.view_height));
  CHECK(test::compare_images(view_a, view_b).mean == 0.0);
  // The notes are drawn: the panel is not its plain background colour.
  const cv::Mat panel = frame_a(cv::Rect(0, a.panel_top, a.width, a.panel_height));
  cv::Mat plain(panel.size(), panel.type(), bgr(palette::kPanel));
  CHECK(test::compare_images(panel, plain).mean > 1.0);
}

TEST_CASE("a feasible plan's frame has no notes panel") {
  // Issue 24, item 7: "violations: 0 0 0" took a quarter of the frame.
  const Plan plan = map3_plan();
  Report feasible;
  feasible.valid = true;
  VideoOptions options;
  options.width = 640;
  options.height = 360;
  const FrameLayout with_report = ReplayFrames(plan, &feasible, options).layout();
  const FrameLayout without = ReplayFrames(plan, nullptr, options).layout();
  CHECK(with_report.panel_height == 0);
  CHECK(with_report.view_height == without.view_height);
  CHECK(with_report.view_width == without.view_width);
  const Report notes = notes_only_report();
  CHECK(ReplayFrames(plan, &notes, options).layout().panel_height > 0);
}

TEST_CASE("a followed agent stays centred while it turns in place") {
  const Plan plan = turning_plan();
  VideoOptions options;
  options.width = 320;
  options.height = 180;
  options.cell_px = 60;  // the 12 x 7 map is larger than the view: the camera moves
  options.follow = 50;
  ReplayFrames frames(plan, nullptr, options);
  cv::Mat image;
  std::optional<FrameLayout> at_stop;
  for (double t : {5.0, 5.25, 5.5, 5.75, 6.0, 8.0}) {  // the turn: heading 0 → 270
    CAPTURE(t);
    frames.frame(t, image);
    const FrameLayout& l = frames.last_layout();
    CHECK(l.px(6) == doctest::Approx(l.view_left + l.view_width / 2.0).epsilon(0.002));
    CHECK(l.py(3) == doctest::Approx(l.view_top + l.view_height / 2.0).epsilon(0.004));
    if (!at_stop) at_stop = l;
    CHECK(l.map_left == at_stop->map_left);  // the camera does not shake
    CHECK(l.map_top == at_stop->map_top);
  }
  // Near the map's edge the view is clamped: the map's left edge at the view's.
  frames.frame(0.0, image);
  CHECK(frames.last_layout().px(-0.5) == frames.last_layout().view_left);
  options.follow = 77;
  test::expect_input_error([&] { ReplayFrames bad(plan, nullptr, options); }, "no agent 77");
}

TEST_CASE("golden frames of framing, selection and violation classes") {
  ScratchDir dir;
  SUBCASE("map3 fitted") {
    VideoOptions options;
    render_frame_png(map3_plan(), nullptr, options, 3.3, dir / "f.png");
    test::check_golden(dir / "f.png", "map3_fitted_t3.3.png");
  }
  SUBCASE("map3 region") {
    VideoOptions options;
    options.width = 640;
    options.height = 360;
    options.region = CellRegion{100, 10, 139, 29};
    render_frame_png(map3_plan(), nullptr, options, 3.3, dir / "f.png");
    test::check_golden(dir / "f.png", "map3_region_t3.3.png");
  }
  SUBCASE("map3 follow") {
    VideoOptions options;
    options.width = 480;
    options.height = 270;
    options.follow = 7;
    render_frame_png(map3_plan(), nullptr, options, 6.1, dir / "f.png");
    test::check_golden(dir / "f.png", "map3_follow7_t6.1.png");
  }
  SUBCASE("map3 selection") {
    VideoOptions options;
    options.width = 640;
    options.height = 360;
    options.follow = 3;
    options.agents = {3, 4, 5};
    render_frame_png(map3_plan(), nullptr, options, 6.1, dir / "f.png");
    test::check_golden(dir / "f.png", "map3_selection_t6.1.png");
  }
  SUBCASE("violations coloured by class") {
    const Plan plan = test::small_plan();
    Report report = test::small_report();
    Violation order;
    order.type = ViolationType::time_order;
    order.agents = {13};
    order.t = 2.4;
    order.detail = "states out of time order";
    report.violations.push_back(order);
    VideoOptions options;
    options.width = 640;
    options.height = 480;
    render_frame_png(plan, &report, options, 2.6, dir / "f.png");
    test::check_golden(dir / "f.png", "small_classes_t2.6.png");
  }
}
