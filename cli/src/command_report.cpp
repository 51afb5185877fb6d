// `mapfkc report`: a review folder for a plan — DIR/index.html with the
// verdict, the summary, the canvas replay and the violation table beside the
// replay video, the velocity chart, the violation sheet and the heatmap, all
// files local. The plan (or an imported one) is judged here unless --report
// gives its validation report. The page is the binary's own; the pictures
// come from the drawing module, and a build without it writes the page
// without them and says so.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "draw_module.hpp"
#include "import_flags.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/plan_digest.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/review/review.hpp"
#include "mapfkc/validator/validator.hpp"

namespace mapfkc::cli {
namespace {

struct ReportFlags {
  std::string plan;
  std::string out;
  std::string report;
  ImportFlags import;  // a foreign plan, judged and shown directly
  std::string size = "1280x720";
  double fps = 30;
  double speed = 1;
  double lead = 3;
  double tolerance = 1e-6;
  std::string video;  // "on", "off" or empty: on up to kVideoByDefaultMaxAgents agents
  ModelFlags model;
};

/// `value` with every string and key that is not UTF-8 escaped (printable()):
/// an importer copies the file's name into the plan's metadata, and the page
/// embeds that as JSON, which must be UTF-8.
Json valid_utf8(const Json& value) {
  if (value.is_string()) {
    const std::string& text = value.get_ref<const std::string&>();
    return is_valid_utf8(text) ? value : Json(printable(text, text.size() * 4 + 4));
  }
  if (value.is_array()) {
    Json out = Json::array();
    for (const Json& item : value) out.push_back(valid_utf8(item));
    return out;
  }
  if (value.is_object()) {
    Json out = Json::object();
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string& key = it.key();
      out[is_valid_utf8(key) ? key : printable(key, key.size() * 4 + 4)] = valid_utf8(it.value());
    }
    return out;
  }
  return value;
}

/// The given report, or the plan judged here; `checked` false when a given
/// report has no digest to tie it to the plan.
Report report_for(const Plan& plan, const ReportFlags& f, bool& checked) {
  checked = true;
  if (!f.report.empty()) {
    if (f.model.any()) {
      throw InputError("--report", "",
                       "the model flags judge the plan here; a given report has its own limits");
    }
    Report report = read_report(f.report);
    if (check_report_of_plan(report, f.report, plan, f.plan) == ReportMatch::counts_only) {
      checked = false;
      std::cerr << "mapfkc report: warning: " << printable(f.report, 200)
                << " not checked against the plan: it has no plan_digest (hand-made, or written "
                   "before digests), only its counts and agent ids match\n";
    }
    return report;
  }
  validator::ValidatorOptions o = validator_options(f.model, f.tolerance);
  // Every violation listed, so that the page's rows and timeline cover the
  // whole plan; the folder's report.json lists as many as `validate` would.
  o.listed_per_type = 0;
  return validator::validate(plan, o);
}

int run_report(const ReportFlags& f) {
  ReviewPictureSettings pictures;
  std::tie(pictures.width, pictures.height) = parse_size(f.size, "--size");
  pictures.fps = f.fps;
  pictures.speed = f.speed;
  const ReviewPictureDrawer drawer = review_picture_drawer();
  if (drawer.check) {
    drawer.check(pictures);  // before any work
  } else if (f.video == "on") {
    throw DrawModuleError("--video on: " + drawer.missing);
  }
  review::ReviewOptions options;
  options.lead_s = f.lead;
  if (f.report.empty())
    options.report_file_per_type = validator::ValidatorOptions{}.listed_per_type;
  // The page and its JSON need valid UTF-8; a file name need not be one.
  options.title = printable(std::filesystem::path(f.plan).filename().string(), 200);
  Plan plan = f.import.load(f.plan);
  plan.planner = valid_utf8(plan.planner);
  // The page names the map by its file name; the map is read already, so
  // only that name is made printable.
  if (!plan.map.embedded()) {
    const std::string name = plan.map.file.filename().string();
    plan.map.file.replace_filename(printable(name, name.size() * 4 + 4));
  }
  bool checked = true;
  const Report report = report_for(plan, f, checked);
  if (!checked) options.title += " (report not checked against the plan)";
  pictures.video =
      f.video.empty() ? plan.agents.size() <= review::kVideoByDefaultMaxAgents : f.video == "on";
  ReviewPictureStats drawn;
  const std::filesystem::path index = review::write_review(
      plan, report, options, f.out,
      [&](const std::filesystem::path& folder, review::ReviewPageAssets& assets) {
        if (drawer.draw) {
          drawn = drawer.draw(plan, report, pictures, folder, assets);
        } else {
          assets.pictures_missing = drawer.missing;
        }
      });
  for (const std::string& warning : drawn.warnings)
    std::cerr << "mapfkc report: warning: " << warning << "\n";
  std::cout << "wrote " << index.string() << ": " << (report.valid ? "feasible" : "INFEASIBLE")
            << ", " << report.violation_total()
            << (report.violation_total() == 1 ? " violation" : " violations") << "; ";
  if (drawer.draw && plan.agents.empty()) {
    std::cout << "no pictures: the plan has no agents\n";
  } else if (drawer.draw) {
    std::cout << (pictures.video ? std::to_string(drawn.video_frames) + " frames of video"
                                 : std::string("no video"))
              << ", a chart of " << drawn.chart_agents << " agents\n";
  } else {
    std::cout << "no pictures: " << drawer.missing << "\n";
  }
  return report.valid ? 0 : 1;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<ReportFlags>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "A review page of a plan: DIR/index.html with the verdict, a summary, an interactive\n"
      "replay (scrub, zoom, hover and follow any agent), the violation table (a click shows\n"
      "the violation in the replay and the video), the velocity chart, the violation sheet,\n"
      "the heatmap and the replay video; every file local, so it opens from file:// or a\n"
      "CI artifact. Exit 0 feasible, 1 infeasible, 2 bad input.\n"
      "  mapfkc report PLAN.json [--report R.json] -o DIR\n"
      "  mapfkc report --import KIND|auto FILE --map FILE.map [--dt S] [--a-max A …] -o DIR");
  cmd->add_option("plan", flags->plan,
                  "The plan (mapfkc.plan); with --import, the foreign plan file")
      ->required();
  cmd->add_option("-o,--output", flags->out, "Output folder (created if missing)")->required();
  cmd->add_option("--report", flags->report,
                  "Its validation report (mapfkc.report); default: judge the plan here");
  cmd->add_option("--size", flags->size, "Video size WxH in pixels (default 1280x720)");
  add_number_option(*cmd, "--fps", flags->fps, "Video frames per second (default 30)")
      ->check(positive_number());
  add_number_option(*cmd, "--speed", flags->speed, "Plan seconds per video second (default 1)")
      ->check(positive_number());
  cmd->add_option("--video", flags->video,
                  "Write replay.mp4 beside the page's own replay: on|off (default on up to " +
                      std::to_string(review::kVideoByDefaultMaxAgents) + " agents, off above)")
      ->check(CLI::IsMember({"on", "off"}));
  add_number_option(*cmd, "--lead", flags->lead,
                    "Plan seconds shown before a violation when its row is clicked (default 3)")
      ->check(non_negative_number());
  add_number_option(*cmd, "--tolerance", flags->tolerance,
                    "Validator tolerance in the unit of each quantity (without --report)")
      ->check(non_negative_number())
      ->capture_default_str();
  flags->import.add_to(*cmd);
  flags->model.add_to(*cmd);
  cmd->footer(import_formats_help());
  cmd->callback([flags, &exit_code] { exit_code = run_report(*flags); });
}

}  // namespace mapfkc::cli
