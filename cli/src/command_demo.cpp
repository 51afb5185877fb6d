// `mapfkc demo`: the main job end to end on the bundled sample — plan,
// validate, then a replay video, a velocity chart, a report and the review
// page (out/report/index.html) in one folder.
#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/format/instance.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/planner/planner.hpp"
#include "mapfkc/review/review.hpp"
#include "mapfkc/validator/validator.hpp"
#include "review_pictures.hpp"

namespace mapfkc::cli {
namespace fs = std::filesystem;
namespace {

struct DemoFlags {
  std::string instance;
  std::string out = "out";
  double speed_step = 0.5;
  std::string heuristic = "h2";
  std::string size = "1280x720";
};

// The bundled sample, found from the working folder (make demo) or the source tree.
fs::path default_instance() {
  const fs::path local = fs::path("samples") / "instances" / "demo.json";
  std::error_code ec;
  if (fs::exists(local, ec)) return local;
  return fs::path(MAPFKC_SOURCE_DIR) / "samples" / "instances" / "demo.json";
}

void copy_atomic(const fs::path& from, const fs::path& to) {
  TemporaryOutput temporary(to);
  std::error_code ec;
  fs::copy_file(from, temporary.path(), fs::copy_options::overwrite_existing, ec);
  if (ec) throw InputError(to.string(), "", "cannot write: " + ec.message());
  temporary.commit();
}

int run_demo(const DemoFlags& flags) {
  const fs::path instance_path =
      flags.instance.empty() ? default_instance() : fs::path(flags.instance);
  // Every option is checked before any work, so that a bad one leaves nothing.
  ReviewPictureSettings pictures;
  std::tie(pictures.width, pictures.height) = parse_size(flags.size, "--size");
  check_review_pictures(pictures);
  planner::PlannerOptions options;
  options.speed_step = flags.speed_step;
  options.heuristic = parse_heuristic(flags.heuristic);
  const Instance instance = read_any_instance(instance_path, ScenOptions{});
  std::error_code ec;
  fs::create_directories(flags.out, ec);
  if (ec) throw InputError(flags.out, "", "cannot create the output folder: " + ec.message());
  const fs::path out(flags.out);
  for (const char* name : {"plan.json", "report.json", "replay.mp4", "chart.png"})
    check_output_path(out / name);

  const planner::PlanResult planned = planner::plan_instance(instance, options);
  write_plan(planned.plan, out / "plan.json");
  std::cout << "planned  " << planned.stats.solved << "/" << planned.stats.agents << " agents of "
            << instance_path.string() << " (SIPP-MAPFKC, " << flags.heuristic << ", speed step "
            << message_number(flags.speed_step) << "): sum of costs "
            << fixed_decimals(planned.stats.sum_of_costs, 2) << " s, makespan "
            << fixed_decimals(planned.stats.makespan, 2) << " s, "
            << fixed_decimals(planned.stats.runtime_s, 3) << " s\n";

  const Report report = validator::validate(planned.plan);
  write_report(report, out / "report.json");
  std::cout << "validated: " << (report.valid ? "feasible" : "INFEASIBLE") << ", "
            << report.violation_total() << " violations\n";

  // The review folder draws the video and the chart once; out/ gets copies.
  review::ReviewOptions review;
  review.title = "the demo plan (" + instance_path.filename().string() + ")";
  ReviewPictureStats stats;
  const fs::path index = review::write_review(
      planned.plan, report, review, out / "report",
      [&](const fs::path& folder, review::ReviewPageAssets& assets) {
        stats = draw_review_pictures(planned.plan, report, pictures, folder, assets);
      });
  for (const std::string& w : stats.warnings) std::cerr << "mapfkc demo: warning: " << w << "\n";
  std::cout << "rendered " << stats.video_frames << " frames (" << stats.video_codec << ") in "
            << fixed_decimals(stats.video_wall_s, 1) << " s\n";
  copy_atomic(out / "report" / "replay.mp4", out / "replay.mp4");
  copy_atomic(out / "report" / "chart.png", out / "chart.png");

  std::cout << "\nwrote\n"
            << "  " << (out / "plan.json").string() << "    the plan\n"
            << "  " << (out / "report.json").string() << "  the validation report\n"
            << "  " << (out / "replay.mp4").string() << "   the replay video\n"
            << "  " << (out / "chart.png").string() << "    the velocity profiles of "
            << stats.chart_agents << " agents\n"
            << "  " << index.string()
            << "  the review page: verdict, violations, video, chart, sheet, heatmap\n";
  return report.valid && planned.unsolved_ids.empty() ? 0 : 1;
}

}  // namespace

void add_demo_command(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<DemoFlags>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "Plan the bundled sample, validate it, and write a video, a chart and a report");
  cmd->add_option("--instance", flags->instance,
                  "Instance to use: a mapfkc.instance JSON or a MovingAI .scen\n"
                  "(default: samples/instances/demo.json)");
  cmd->add_option("--out", flags->out, "Output folder")->capture_default_str();
  add_number_option(*cmd, "--speed-step", flags->speed_step, "Speed discretization step, m/s")
      ->check(positive_number())
      ->capture_default_str();
  cmd->add_option("--heuristic", flags->heuristic, "h1, h2 or h3")
      ->check(CLI::IsMember({"h1", "h2", "h3"}))
      ->capture_default_str();
  cmd->add_option("--size", flags->size, "Video size WxH")->capture_default_str();
  cmd->callback([flags, &exit_code] { exit_code = run_demo(*flags); });
}

}  // namespace mapfkc::cli
