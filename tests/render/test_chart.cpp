#include <array>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "chart_axes.hpp"
#include "colour_map.hpp"
#include "mapfkc/render/chart.hpp"
#include "render_test_support.hpp"
#include "synthetic_plan.hpp"

using namespace mapfkc;
using namespace mapfkc::render;
using test::ScratchDir;

namespace {

/// The colour at a continuous pixel position.
cv::Vec3b pixel_at(const cv::Mat& image, double x, double y) {
  return image.at<cv::Vec3b>(static_cast<int>(y), static_cast<int>(x));
}

/// True if `c` (BGR) is within `tolerance` of `expected` in every channel.
bool near(cv::Vec3b c, Rgb expected, int tolerance = 40) {
  return std::abs(c[2] - expected.r) <= tolerance && std::abs(c[1] - expected.g) <= tolerance &&
         std::abs(c[0] - expected.b) <= tolerance;
}

}  // namespace

TEST_CASE("nice ticks are 1, 2 or 5 times a power of ten") {
  const Ticks t = nice_ticks(0.0, 12.0, 6);
  CHECK(t.step == 2.0);
  CHECK(t.values.front() == 0.0);
  CHECK(t.values.back() == 12.0);
  CHECK(t.decimals == 0);
  const Ticks v = nice_ticks(-0.06, 2.2, 5);
  CHECK(v.step == doctest::Approx(0.5));
  CHECK(v.decimals == 1);
  CHECK(v.values.front() == 0.0);
  CHECK(tick_label(-0.0, 1) == "0.0");
  CHECK(tick_label(1.5, 1) == "1.5");
}

TEST_CASE("a chart has its lines and axes where the data puts them") {
  ScratchDir dir;
  const Plan plan = test::small_plan();
  ChartOptions options;
  options.width = 800;
  options.height = 500;
  options.agents = {1};
  options.accel = true;
  const ChartInfo info = render_chart(plan, nullptr, options, dir / "chart.png");
  REQUIRE(info.agents == std::vector<int>{1});
  REQUIRE(info.accel);
  const cv::Mat image = cv::imread((dir / "chart.png").string());
  REQUIRE(image.cols == 800);
  REQUIRE(image.rows == 500);
  const ChartPanel& speed = info.speed;
  CHECK(speed.t_min == 0.0);
  CHECK(speed.t_max == 4.0);  // the last state of the agents shown
  CHECK(speed.value_max >= 2.0);
  const Rgb line = series_colour(0);
  // Agent 1: 0 -> 2 m/s over [0, 2], 2 -> 1 over [2, 3], 1 -> 0 over [3, 4], then parked.
  CHECK(near(pixel_at(image, speed.x_of(1.0), speed.y_of(1.0)), line));
  CHECK(near(pixel_at(image, speed.x_of(2.0), speed.y_of(2.0) + 1), line));
  CHECK(near(pixel_at(image, speed.x_of(2.5), speed.y_of(1.5)), line));
  CHECK(near(pixel_at(image, speed.x_of(3.5), speed.y_of(0.5)), line));
  CHECK(near(pixel_at(image, speed.x_of(3.9), speed.y_of(0.1)), line));
  // Off the line: background.
  CHECK(near(pixel_at(image, speed.x_of(1.2), speed.y_of(1.6)), palette::kWhite, 8));
  CHECK(near(pixel_at(image, speed.x_of(3.3), speed.y_of(1.3)), palette::kWhite, 8));
  // The v_max line (dashed, starting at the left edge) at 2 m/s.
  CHECK(near(pixel_at(image, speed.left + 3, speed.y_of(2.0)), palette::kChartLimit));
  // The frame, just outside the plot area, and a tick at t = 0 below it.
  CHECK(pixel_at(image, speed.left - 1, speed.top + speed.height / 2.0) == cv::Vec3b(30, 30, 30));
  CHECK(pixel_at(image, speed.left + speed.width / 2.0, speed.top - 1) == cv::Vec3b(30, 30, 30));
  CHECK(pixel_at(image, speed.left, speed.top + speed.height + 3) == cv::Vec3b(30, 30, 30));
  // Acceleration: +1 on [0, 2], -1 on [2, 4].
  const ChartPanel& accel = *info.accel;
  CHECK(accel.top > speed.top + speed.height);
  CHECK(near(pixel_at(image, accel.x_of(1.0), accel.y_of(1.0)), line));
  CHECK(near(pixel_at(image, accel.x_of(3.0), accel.y_of(-1.0)), line));
  CHECK(near(pixel_at(image, accel.x_of(2.0), accel.y_of(0.0)), line));  // the step down
  CHECK(near(pixel_at(image, accel.x_of(1.2), accel.y_of(-0.3)), palette::kWhite, 8));
}

TEST_CASE("by default a chart shows a few of the longest plans") {
  ScratchDir dir;
  Plan plan = test::aisle_plan(map_ref_from_file(test::samples("maps/map1.map")), 20, 20.0);
  // Make three agents clearly the longest: they start later, so they reach
  // their goals later (a wait after the goal would not count: arrival_time).
  for (int id : {3, 11, 17}) {
    std::vector<State>& states = plan.agents[id].states;
    for (State& s : states) s.t += 50.0 + id;
    State first = states.front();
    first.t = 0.0;
    states.insert(states.begin(), first);
  }
  ChartOptions options;
  options.width = 640;
  options.height = 400;
  const ChartInfo info = render_chart(plan, nullptr, options, dir / "chart.png");
  REQUIRE(info.agents.size() == 5);
  CHECK(std::is_sorted(info.agents.begin(), info.agents.end()));
  for (int id : {3, 11, 17}) {
    CHECK(std::find(info.agents.begin(), info.agents.end(), id) != info.agents.end());
  }
  CHECK(info.speed.t_max == plan.agents[17].states.back().t);
}

TEST_CASE("a chart with a report marks its violations and uses its limits") {
  ScratchDir dir;
  const Plan plan = test::small_plan();
  const Report report = test::small_report();
  ChartOptions options;
  options.width = 800;
  options.height = 500;
  options.agents = {1};
  const ChartInfo info = render_chart(plan, &report, options, dir / "chart.png");
  const cv::Mat image = cv::imread((dir / "chart.png").string());
  // The report's v_max is 1.5; its speed violation of agent 1 is at t = 1.5.
  CHECK(near(pixel_at(image, info.speed.left + 3, info.speed.y_of(1.5)), palette::kChartLimit));
  bool ring = false;
  const double x = info.speed.x_of(1.5);
  const double y = info.speed.y_of(1.5);
  for (int dy = -12; dy <= 12 && !ring; ++dy) {
    ring = near(pixel_at(image, x, y + dy), palette::kViolation, 50);
  }
  CHECK(ring);
}

TEST_CASE("a chart is deterministic") {
  ScratchDir dir;
  const Plan plan = test::small_plan();
  ChartOptions options;
  options.accel = true;
  render_chart(plan, nullptr, options, dir / "a.png");
  render_chart(plan, nullptr, options, dir / "b.png");
  CHECK(test::file_bytes(dir / "a.png") == test::file_bytes(dir / "b.png"));
}

TEST_CASE("bad chart input is an InputError and leaves no file") {
  ScratchDir dir;
  const Plan plan = test::small_plan();
  ChartOptions options;
  options.agents = {0, 99};
  test::expect_input_error([&] { render_chart(plan, nullptr, options, dir / "c.png"); },
                           "no agent with id 99");
  options.agents = {};
  test::expect_input_error([&] { render_chart(plan, nullptr, options, dir / "c.jpg"); }, ".png");
  options.width = 10;
  test::expect_input_error([&] { render_chart(plan, nullptr, options, dir / "c.png"); }, "size");
  options.width = 640;
  test::expect_input_error([&] { render_chart(plan, nullptr, options, dir / "missing" / "c.png"); },
                           (dir / "missing" / "c.png").string());
  CHECK(std::filesystem::is_empty(dir.path()));
}

namespace {

// CIE 1976 L*a*b* of an sRGB colour (D65), for colour distances as people see them.
std::array<double, 3> lab_of(Rgb c) {
  auto linear = [](std::uint8_t u) {
    const double v = u / 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double r = linear(c.r), g = linear(c.g), b = linear(c.b);
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  auto f = [](double t) {
    return t > 216.0 / 24389 ? std::cbrt(t) : (24389.0 / 27 * t + 16) / 116;
  };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

double lab_distance(Rgb a, Rgb b) {
  const auto p = lab_of(a);
  const auto q = lab_of(b);
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

}  // namespace

TEST_CASE("chart line colours are far from every violation class colour") {
  for (std::size_t i = 0; i < 12; ++i) {
    for (const ViolationClass klass : kViolationClasses) {
      INFO("series " << i << " against " << name_of(klass));
      CHECK(lab_distance(series_colour(i), class_colour(klass)) >= 40.0);
    }
    // And from the grey of the limit lines.
    CHECK(lab_distance(series_colour(i), palette::kChartLimit) >= 30.0);
  }
}
