// Culprits named: an agent in a violation is labelled in
// frames even where its label does not fit inside the disk; the followed
// agent is marked; goal marks can name their agents; a sheet's thumbnail
// rings its episode's agents alone.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "colour_map.hpp"
#include "frame_overlay.hpp"
#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/render/sheet.hpp"
#include "motion_sampler.hpp"
#include "render_test_support.hpp"
#include "replay_frames.hpp"

using namespace mapfkc;
using namespace mapfkc::render;
using test::ScratchDir;

namespace {

bool is(const cv::Vec3b& c, Rgb rgb) { return c[2] == rgb.r && c[1] == rgb.g && c[0] == rgb.b; }

/// Pixels of exactly `rgb` inside `rect` of `image`.
int count_colour(const cv::Mat& image, const cv::Rect& rect, Rgb rgb) {
  int n = 0;
  for (int y = rect.y; y < rect.y + rect.height; ++y)
    for (int x = rect.x; x < rect.x + rect.width; ++x) n += is(image.at<cv::Vec3b>(y, x), rgb);
  return n;
}

/// Pixels near `rgb` (each channel within `tolerance`) inside `rect`.
int count_near(const cv::Mat& image, const cv::Rect& rect, Rgb rgb, int tolerance) {
  int n = 0;
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    for (int x = rect.x; x < rect.x + rect.width; ++x) {
      const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
      n += std::abs(c[2] - rgb.r) <= tolerance && std::abs(c[1] - rgb.g) <= tolerance &&
           std::abs(c[0] - rgb.b) <= tolerance;
    }
  }
  return n;
}

cv::Rect view_of(const FrameLayout& l) {
  return {l.view_left, l.view_top, l.view_width, l.view_height};
}

VideoOptions small_frame() {
  VideoOptions o;
  o.width = 320;
  o.height = 180;
  o.labels = false;  // no label fits: only those that must be named are drawn
  return o;
}

}  // namespace

/// Pixels of `rgb` within a few radii of agent `i`'s disk at the frame's time.
int near_agent(const cv::Mat& image, const FrameLayout& l, const AgentPose& pose, Rgb rgb) {
  const double r = 0.5 * l.scale;
  const cv::Rect around(static_cast<int>(l.px(pose.x) - 4 * r),
                        static_cast<int>(l.py(pose.y) - 2 * r), static_cast<int>(8 * r),
                        static_cast<int>(4 * r));
  return count_colour(image, around & view_of(l), rgb);
}

TEST_CASE("an agent in a violation is labelled beside its disk when the label does not fit") {
  const Plan plan = test::small_plan();
  // At 2.5 s: the collision of 0 and 2 (2 to 3.5 s) and agent 1's speed
  // violation (1.5 s, shown for a second) are showing; agent 13 is in none.
  const Report report = test::small_report();
  const VideoOptions options = small_frame();
  cv::Mat with, without;
  ReplayFrames judged(plan, &report, options);
  judged.frame(2.5, with);
  const FrameLayout l = judged.last_layout();
  ReplayFrames plain(plan, nullptr, options);
  plain.frame(2.5, without);
  CHECK(count_colour(without, view_of(plain.last_layout()), palette::kBar) == 0);
  MotionSampler sampler(plan);
  const std::vector<AgentPose> poses = sampler.sample(2.5);
  for (std::size_t i = 0; i < 3; ++i) {
    CAPTURE(plan.agents[i].id);
    CHECK(near_agent(with, l, poses[i], palette::kBar) > 20);  // the label's box
  }
  REQUIRE(plan.agents[3].id == 13);
  REQUIRE(poses[3].present);
  CHECK(near_agent(with, l, poses[3], palette::kBar) == 0);
  // Once nothing shows, no label.
  judged.frame(5.0, with);
  CHECK(count_colour(with, view_of(judged.last_layout()), palette::kBar) == 0);
}

TEST_CASE("--follow marks the followed agent with a white ring and names it") {
  const Plan plan = test::small_plan();
  VideoOptions options = small_frame();
  cv::Mat plain_image, followed_image;
  ReplayFrames plain(plan, nullptr, options);
  plain.frame(3.0, plain_image);
  options.follow = 1;
  ReplayFrames followed(plan, nullptr, options);
  followed.frame(3.0, followed_image);
  const FrameLayout& l = followed.last_layout();
  MotionSampler sampler(plan);
  const std::vector<AgentPose> poses = sampler.sample(3.0);
  // The heading notches are white too: the ring adds many more around agent 1
  // and none elsewhere; its label box is beside it.
  const FrameLayout& lp = plain.last_layout();
  CHECK(near_agent(followed_image, l, poses[1], palette::kWhite) >
        near_agent(plain_image, lp, poses[1], palette::kWhite) + 40);
  for (std::size_t i : {0, 2, 3}) {
    if (!poses[i].present) continue;
    CAPTURE(i);
    CHECK(near_agent(followed_image, l, poses[i], palette::kWhite) ==
          near_agent(plain_image, lp, poses[i], palette::kWhite));
  }
  CHECK(near_agent(followed_image, l, poses[1], palette::kBar) > 20);
}

TEST_CASE("--goals labelled writes each agent's id beside its goal mark") {
  const Plan plan = test::small_plan();
  VideoOptions options = small_frame();
  options.width = 640;
  options.height = 360;
  cv::Mat plain_image, labelled_image;
  ReplayFrames plain(plan, nullptr, options);
  plain.frame(0.0, plain_image);
  options.goal_labels = true;
  ReplayFrames labelled(plan, nullptr, options);
  labelled.frame(0.0, labelled_image);
  const FrameLayout& l = labelled.last_layout();
  cv::Mat difference;
  cv::absdiff(plain_image, labelled_image, difference);
  cv::Mat changed;
  cv::cvtColor(difference, changed, cv::COLOR_BGR2GRAY);
  const cv::Mat mask = changed > 0;
  REQUIRE(cv::countNonZero(mask) > 20);
  // Every changed pixel is at the lower right of a goal mark, within a cell.
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      if (mask.at<std::uint8_t>(y, x) == 0) continue;
      bool near_goal = false;
      for (const PlanAgent& a : plan.agents) {
        const double dx = x - l.px(a.goal.x);
        const double dy = y - l.py(a.goal.y);
        near_goal = near_goal ||
                    (dx > 0 && dx < l.scale * 1.2 && dy > -l.scale * 0.2 && dy < l.scale * 0.8);
      }
      CAPTURE(x);
      CAPTURE(y);
      CHECK(near_goal);
      if (!near_goal) return;
    }
  }
}

TEST_CASE("a sheet's thumbnail rings its episode's agents alone") {
  ScratchDir dir;
  const Plan plan = test::small_plan();
  // Agent 1's speed violation at 1.5 s still shows at 2 s, when the
  // collision episode of 0 and 2 begins: its thumbnail must not ring agent 1.
  const Report report = test::small_report();
  const SheetInfo info = render_violation_sheet(plan, report, {}, dir / "sheet.png");
  const cv::Mat sheet = cv::imread((dir / "sheet.png").string());
  REQUIRE(info.tiles.size() == 2);
  const SheetTile& collision = info.tiles[0];
  REQUIRE(collision.type == ViolationType::collision);
  const cv::Rect picture(collision.left, collision.top, collision.width, collision.width);
  CHECK(count_near(sheet, picture, palette::kViolation, 30) > 20);
  CHECK(count_near(sheet, picture, class_colour(ViolationClass::limit), 30) == 0);
  const SheetTile& speed = info.tiles[1];
  const cv::Rect speed_picture(speed.left, speed.top, speed.width, speed.width);
  CHECK(count_near(sheet, speed_picture, class_colour(ViolationClass::limit), 30) > 20);
  CHECK(count_near(sheet, speed_picture, palette::kViolation, 30) == 0);
}

TEST_CASE("a sheet's thumbnail is centred on its culprits at the time it shows") {
  ScratchDir dir;
  Plan plan;
  plan.map = map_ref_from_file(std::filesystem::path(MAPFKC_SAMPLES) / "maps" / "map1.map");
  for (int id : {0, 1}) {
    PlanAgent a;
    a.id = id;
    a.goal = {20.0 + id, 12};
    a.states = {{0, 20.0 + id, 12, 0, 0}, {4, 20.0 + id, 12, 0, 0}};
    plan.agents.push_back(a);
  }
  Report report;
  report.valid = false;
  report.agents = 2;
  report.states = 4;
  Violation v;
  v.type = ViolationType::collision;
  v.agents = {0, 1};
  v.t = 1;
  v.t_end = 3;
  v.t_worst = 2;
  v.min_distance = 1.0;
  v.required = 1.0;
  v.at = Point{40, 20};  // far from both (a report's point need not be where they are drawn)
  report.violations = {v};
  const SheetInfo info = render_violation_sheet(plan, report, {}, dir / "sheet.png");
  const cv::Mat sheet = cv::imread((dir / "sheet.png").string());
  REQUIRE(info.tiles.size() == 1);
  const SheetTile& tile = info.tiles[0];
  const cv::Rect picture(tile.left, tile.top, tile.width, tile.width);
  double sx = 0, sy = 0;
  int n = 0;
  for (int y = picture.y; y < picture.y + picture.height; ++y) {
    for (int x = picture.x; x < picture.x + picture.width; ++x) {
      const cv::Vec3b c = sheet.at<cv::Vec3b>(y, x);
      if (std::abs(c[2] - palette::kViolation.r) > 30 ||
          std::abs(c[1] - palette::kViolation.g) > 30 ||
          std::abs(c[0] - palette::kViolation.b) > 30)
        continue;
      sx += x;
      sy += y;
      ++n;
    }
  }
  REQUIRE(n > 20);
  CHECK(std::abs(sx / n - (picture.x + picture.width / 2.0)) < picture.width * 0.05);
  CHECK(std::abs(sy / n - (picture.y + picture.height / 2.0)) < picture.height * 0.05);
}
