// The congestion heatmap (render/include/mapfkc/render/heatmap.hpp): the
// seconds counted per cell, the picture's framing, bad options.
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "mapfkc/format/motion.hpp"
#include "mapfkc/render/heatmap.hpp"
#include "motion_sampler.hpp"
#include "render_test_support.hpp"

using namespace mapfkc;
using namespace mapfkc::render;
using test::ScratchDir;

namespace {

/// One agent on the small map: waits 4 s at (1, 3), then moves one cell
/// east in 1 s, then waits 2 s at (2, 3).
Plan one_agent_plan() {
  Plan plan = test::small_plan();
  PlanAgent agent;
  agent.id = 5;
  agent.goal = {2, 3};
  agent.states = {{0, 1, 3, 0, 0}, {4, 1, 3, 0, 0}, {5, 2, 3, 0, 0}, {7, 2, 3, 0, 0}};
  plan.agents = {agent};
  return plan;
}

double seconds_at(const Plan& plan, HeatmapQuantity what, int x, int y) {
  return heatmap_seconds(plan, what)[static_cast<std::size_t>(y * plan.map.grid.width() + x)];
}

/// The occupancy of every cell by sampling the plan every `step` seconds, a
/// cell counted once a sample however many agents overlap it (the way the
/// heatmap used to count), for comparing with the exact count.
std::vector<double> sampled_occupancy(const Plan& plan, double step) {
  const Grid& grid = plan.map.grid;
  std::vector<double> out(static_cast<std::size_t>(grid.cell_count()), 0.0);
  std::vector<char> hit(out.size());
  const double end = plan_end_s(plan);
  for (double t = step / 2; t < end; t += step) {
    std::fill(hit.begin(), hit.end(), 0);
    for (const PlanAgent& agent : plan.agents) {
      const double r = plan.model_of(agent).radius_m;
      for (std::size_t k = 0; k + 1 < agent.states.size(); ++k) {
        const State& a = agent.states[k];
        const State& b = agent.states[k + 1];
        if (t < a.t || t >= b.t) continue;
        const Pose p = pose_between(a, b, t);
        for (int y = 0; y < grid.height(); ++y) {
          for (int x = 0; x < grid.width(); ++x) {
            const double dx = std::max(0.0, std::abs(p.x - x) - 0.5);
            const double dy = std::max(0.0, std::abs(p.y - y) - 0.5);
            if (dx * dx + dy * dy < r * r) hit[static_cast<std::size_t>(y * grid.width() + x)] = 1;
          }
        }
      }
    }
    for (std::size_t i = 0; i < out.size(); ++i) out[i] += hit[i] ? step : 0.0;
  }
  return out;
}

}  // namespace

TEST_CASE("the heatmap's seconds are exact, whatever the plan's length") {
  Plan plan = one_agent_plan();
  // A wait of 0.03 s, no multiple of any sampling step, then the move east.
  plan.agents[0].states = {{0, 1, 3, 0, 0}, {0.03, 1, 3, 0, 0}, {1.03, 2, 3, 0, 0}};
  CHECK(seconds_at(plan, HeatmapQuantity::waiting, 1, 3) == doctest::Approx(0.03).epsilon(1e-12));
  CHECK(seconds_at(plan, HeatmapQuantity::occupancy, 1, 3) == doctest::Approx(1.03).epsilon(1e-12));
  // The disk of radius 0.5 leaves cell (1, 3) only as it reaches (2, 3), and
  // enters (2, 3) at once: the whole second of the move counts in both.
  CHECK(seconds_at(plan, HeatmapQuantity::occupancy, 2, 3) == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(seconds_at(plan, HeatmapQuantity::occupancy, 1, 2) == 0.0);  // touched along its edge only
  ScratchDir dir;
  HeatmapOptions waiting;
  waiting.what = HeatmapQuantity::waiting;
  CHECK(render_heatmap(plan, waiting, dir / "short.png").max_seconds ==
        doctest::Approx(0.03).epsilon(1e-12));

  // A legal wait of 9e8 s: the count is per motion piece, so this is as
  // quick as a one-second wait (sampled every 0.05 s it would be 1.8e10 samples).
  plan.agents[0].states = {{0, 1, 3, 0, 0}, {9e8, 1, 3, 0, 0}, {9e8 + 1, 2, 3, 0, 0}};
  CHECK(seconds_at(plan, HeatmapQuantity::occupancy, 1, 3) == 9e8 + 1);
  CHECK(seconds_at(plan, HeatmapQuantity::waiting, 1, 3) == 9e8);
  CHECK(render_heatmap(plan, HeatmapOptions{}, dir / "long.png").max_seconds == 9e8 + 1);
}

TEST_CASE("the heatmap's closed form agrees with fine sampling on every cell") {
  // The small fixture's agents (accelerating, braking, turning, gliding
  // along cell edges) and a diagonal move of a wider disk that speeds up and
  // slows down, crossing agent 2's cells while it is there.
  Plan plan = test::small_plan();
  PlanAgent diagonal;
  diagonal.id = 9;
  diagonal.goal = {9, 0};
  diagonal.model = plan.model;
  diagonal.model->radius_m = 0.8;
  diagonal.states = {{0, 1.2, 4.7, 0, 0}, {2.5, 4.0, 2.6, 0, 1.5}, {6, 8.7, 0.3, 0, 0.2}};
  plan.agents.push_back(diagonal);
  const std::vector<double> exact = heatmap_seconds(plan, HeatmapQuantity::occupancy);
  const std::vector<double> sampled = sampled_occupancy(plan, 1e-4);
  REQUIRE(exact.size() == sampled.size());
  double busiest = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    CAPTURE(i % 12);  // the cell
    CAPTURE(i / 12);
    CHECK(exact[i] == doctest::Approx(sampled[i]).epsilon(2e-3));
    busiest = std::max(busiest, exact[i]);
  }
  CHECK(busiest > 1.0);
}

TEST_CASE("the heatmap follows the validator's motion where a speed is negative") {
  // From (3, 3) at -1 m/s to (4, 3) at 3 m/s in 1 s: the length matches the
  // speeds, but s(τ) = −τ + 2τ² takes the disk 0.125 m behind its start over
  // τ in (0, 0.5), into cell (2, 3), which a disk held at its start only
  // touches along the edge. Then a stretched move (2 m where the speeds say
  // 1 m) back over the row.
  Plan plan = one_agent_plan();
  plan.agents[0].states = {{0, 3, 3, 0, -1}, {1, 4, 3, 0, 3}, {2, 6, 3, 0, 0}};
  CHECK(pose_between(plan.agents[0].states[0], plan.agents[0].states[1], 0.25).x ==
        doctest::Approx(2.875));
  CHECK(seconds_at(plan, HeatmapQuantity::occupancy, 2, 3) == doctest::Approx(0.5).epsilon(1e-12));
  const std::vector<double> exact = heatmap_seconds(plan, HeatmapQuantity::occupancy);
  const std::vector<double> sampled = sampled_occupancy(plan, 1e-4);
  for (std::size_t i = 0; i < exact.size(); ++i) {
    CAPTURE(i);
    CHECK(exact[i] == doctest::Approx(sampled[i]).epsilon(2e-3));
  }
}

TEST_CASE("a disk wider than the map covers every cell, as cheaply as a small one") {
  Plan plan = one_agent_plan();
  plan.agents[0].model = plan.model;
  plan.agents[0].model->radius_m = 1e9;  // positive, so a plan may say it
  plan.agents[0].goal = {0, 0};          // never reached: every state counts
  for (const double s : heatmap_seconds(plan, HeatmapQuantity::occupancy))
    CHECK(s == doctest::Approx(7.0));
}

TEST_CASE("the heatmap counts a cell once when two agents are there at once") {
  Plan plan = one_agent_plan();
  PlanAgent other = plan.agents[0];
  other.id = 6;
  other.goal = {3, 3};
  other.states = {{2, 1, 3, 0, 0}, {6, 1, 3, 0, 0}, {7, 3, 3, 0, 0}};  // at (1, 3) over [2, 6]
  plan.agents.push_back(other);
  // Agent 5 is at (1, 3) over [0, 5], agent 6 over [2, 6.5]: their union.
  CHECK(seconds_at(plan, HeatmapQuantity::occupancy, 1, 3) == doctest::Approx(6.5));
}

TEST_CASE("an agent parked at its goal after it arrives for good counts no more") {
  Plan plan = one_agent_plan();
  // It passes its goal (2, 3), comes back at t = 7 and stays until t = 1000,
  // as an imported plan holds agents at their goals to the makespan.
  plan.agents[0].states = {{0, 1, 3, 0, 0}, {1, 2, 3, 0, 0}, {2, 3, 3, 0, 0},
                           {5, 3, 3, 0, 0}, {7, 2, 3, 0, 0}, {1000, 2, 3, 0, 0}};
  // (2, 3): swept on the way out [0, 2] and on the way back [5, 7]; not after.
  CHECK(seconds_at(plan, HeatmapQuantity::occupancy, 2, 3) == doctest::Approx(4.0));
  CHECK(seconds_at(plan, HeatmapQuantity::waiting, 2, 3) == 0.0);
  CHECK(seconds_at(plan, HeatmapQuantity::waiting, 3, 3) == doctest::Approx(3.0));
  // An agent that never reaches its goal counts to its last state.
  plan.agents[0].goal = {5, 5};
  CHECK(seconds_at(plan, HeatmapQuantity::occupancy, 2, 3) == doctest::Approx(997.0));
}

TEST_CASE("the heatmap counts seconds per cell") {
  ScratchDir dir;
  const Plan plan = one_agent_plan();
  HeatmapOptions options;
  options.what = HeatmapQuantity::waiting;
  const HeatmapInfo waiting = render_heatmap(plan, options, dir / "w.png");
  CHECK(waiting.max_seconds == doctest::Approx(4.0).epsilon(0.02));  // the first wait
  options.what = HeatmapQuantity::occupancy;
  const HeatmapInfo occupancy = render_heatmap(plan, options, dir / "o.png");
  // A disk of radius 0.5 covers its cell the whole 7 s it runs.
  CHECK(occupancy.max_seconds == doctest::Approx(5.0).epsilon(0.02));
  CHECK(occupancy.width % 2 == 0);
  CHECK(occupancy.height % 2 == 0);
  const cv::Mat image = cv::imread((dir / "o.png").string());
  CHECK(image.cols == occupancy.width);
  CHECK(test::file_bytes(dir / "o.png") ==
        (render_heatmap(plan, options, dir / "o2.png"), test::file_bytes(dir / "o2.png")));
  options.cell_px = 0;
  test::expect_input_error([&] { render_heatmap(plan, options, dir / "x.png"); }, "cell_px");
  options.cell_px.reset();
  test::expect_input_error([&] { render_heatmap(plan, options, dir / "x.mp4"); }, ".png");
}
