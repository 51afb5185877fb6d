// `mapfkc render`: a replay video of a plan (H.264 MP4), one frame of it as a
// PNG with --at, or the violation sheet of a report with --sheet. A progress
// bar on a terminal, one summary line at the end.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "import_flags.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/plan_digest.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/render/sheet.hpp"
#include "mapfkc/render/video.hpp"

namespace mapfkc::cli {
namespace {

struct RenderFlags {
  std::string plan;
  std::string out;
  std::string size = "1280x720";
  double fps = 30;
  double speed = 1;
  std::optional<double> from;
  std::optional<double> to;
  std::optional<double> at;
  std::string labels = "on";
  std::string goals = "plain";
  double trails = 0;
  std::string report;
  std::optional<int> cell_px;
  std::string region;
  std::optional<int> follow;
  std::string agents;
  std::string sheet;
  ImportFlags import;  // a foreign plan, rendered directly
  ModelFlags model;
};

/// "X0,Y0,X1,Y1" or "3,17,42": integers separated by commas; InputError
/// naming the flag otherwise.
std::vector<int> parse_int_list(const std::string& text, const std::string& flag) {
  std::vector<int> values;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::optional<int> value =
        read_integer<int>(std::string_view(text).substr(begin, end - begin));
    if (!value) {
      throw InputError(flag, "", "expects integers separated by commas, found '" + text + "'");
    }
    values.push_back(*value);
    begin = end + 1;
  }
  return values;
}

/// "[=========>          ]  45%  123/270 frames" on stderr, redrawn in place
/// when the percentage changes.
class ProgressBar {
 public:
  void update(std::size_t done, std::size_t total) {
    const int percent = total == 0 ? 100 : static_cast<int>(done * 100 / total);
    if (percent == shown_) return;
    shown_ = percent;
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    std::string bar(static_cast<std::size_t>(filled), '=');
    if (filled < kWidth)
      bar += '>' + std::string(static_cast<std::size_t>(kWidth - filled - 1), ' ');
    std::fprintf(stderr, "\rrendering [%s] %3d%%  %zu/%zu frames", bar.c_str(), percent, done,
                 total);
    std::fflush(stderr);
  }
  void clear() const {
    if (shown_ >= 0) std::fprintf(stderr, "\r\033[K");
  }

 private:
  int shown_ = -1;
};

render::VideoOptions video_options(const RenderFlags& f) {
  render::VideoOptions options;
  std::tie(options.width, options.height) = parse_size(f.size, "--size");
  options.fps = f.fps;
  options.speed = f.speed;
  options.from_s = f.from;
  options.to_s = f.to;
  options.labels = f.labels == "on";
  options.goal_labels = f.goals == "labelled";
  options.trails_s = f.trails;
  options.cell_px = f.cell_px;
  options.follow = f.follow;
  if (!f.region.empty()) {
    const std::vector<int> r = parse_int_list(f.region, "--region");
    if (r.size() != 4)
      throw InputError("--region", "", "expects X0,Y0,X1,Y1 (cells), found '" + f.region + "'");
    options.region = render::CellRegion{r[0], r[1], r[2], r[3]};
  }
  if (!f.agents.empty()) options.agents = parse_int_list(f.agents, "--agents");
  return options;
}

std::string fixed(double value, int decimals) { return fixed_decimals(value, decimals); }

int run_render(const RenderFlags& f) {
  const render::VideoOptions options = video_options(f);
  Plan plan = f.import.load(f.plan);
  // The report judged the plan as its file has it, before any model flag.
  std::optional<Report> report;
  if (!f.report.empty()) {
    report = read_report(f.report);
    if (check_report_of_plan(*report, f.report, plan, f.plan) == ReportMatch::counts_only)
      std::cerr << "mapfkc render: warning: " << printable(f.report, 200)
                << " not checked against the plan: it has no plan_digest (hand-made, or written "
                   "before digests), only its counts and agent ids match\n";
  }
  apply_model_flags(f.model, plan);
  const Report* judged = report ? &*report : nullptr;

  if (!f.sheet.empty()) {
    if (!report) throw InputError("--sheet", "", "needs a --report to show");
    const SheetInfo sheet =
        render::render_violation_sheet(plan, *report, render::SheetOptions{}, f.sheet);
    std::cout << "wrote " << f.sheet << ": " << sheet.tiles.size() << " violation episodes";
    if (sheet.more > 0) std::cout << " (and " << sheet.more << " more)";
    std::cout << ", " << sheet.width << "x" << sheet.height << "\n";
    return 0;
  }
  if (f.at) {
    const render::FrameSize size = render::render_frame_png(plan, judged, options, *f.at, f.out);
    std::cout << "wrote " << f.out << ": the frame at t = " << fixed(*f.at, 2) << " s, "
              << size.width << "x" << size.height << "\n";
    return 0;
  }
  ProgressBar bar;
  std::function<void(std::size_t, std::size_t)> progress;
  if (stderr_is_terminal())
    progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  const render::VideoStats stats = render::render_video(plan, judged, options, f.out, progress);
  bar.clear();
  for (const std::string& warning : stats.warnings)
    std::cerr << "mapfkc render: warning: " << warning << "\n";
  const std::string codec =
      stats.codec == "avc1" ? "H.264 (avc1)" : "MPEG-4 Part 2 (" + stats.codec + ")";
  std::cout << "wrote " << f.out << ": " << stats.frames << " frames, "
            << fixed(stats.plan_seconds, 2) << " s of plan at "
            << fixed(options.fps, options.fps == static_cast<int>(options.fps) ? 0 : 2) << " fps, "
            << stats.size.width << "x" << stats.size.height << ", " << codec << "; "
            << fixed(stats.wall_s, 2) << " s wall ("
            << fixed(stats.frames / std::max(stats.wall_s, 1e-9), 1) << " frames/s, "
            << fixed(stats.encode_s, 2) << " s encoding)\n";
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<RenderFlags>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Replay a plan as an H.264 MP4 video, drawn headless (no display needed);\n"
      "with --at T, write the single frame at plan time T as a PNG;\n"
      "with --report R --sheet S.png, a picture of R's violation episodes");
  cmd->add_option("plan", flags->plan,
                  "The plan (mapfkc.plan); with --import, the foreign plan file")
      ->required();
  CLI::Option* out = cmd->add_option("-o,--output", flags->out, "Output .mp4 (or .png with --at)");
  cmd->add_option("--size", flags->size,
                  "Largest frame WxH in pixels (default 1280x720); the frame takes the map's "
                  "(or region's) aspect ratio, even sides");
  add_number_option(*cmd, "--cell-px", flags->cell_px,
                    "Pixels per cell instead of fitting the size")
      ->check(whole_number_in(1, 512));
  cmd->add_option("--region", flags->region, "Show only cells X0,Y0,X1,Y1 (corners included)");
  add_number_option(*cmd, "--follow", flags->follow,
                    "Keep agent ID centred (the view clamped to the map or region), marked with\n"
                    "a white ring and labelled; the frame is --size");
  cmd->add_option("--agents", flags->agents,
                  "Select agents ID,ID,...: highlighted, labelled and trailed, the others dimmed");
  add_number_option(*cmd, "--fps", flags->fps, "Video frames per second, 1 to 1000 (default 30)")
      ->check(positive_number());
  add_number_option(*cmd, "--speed", flags->speed, "Plan seconds per video second (default 1)")
      ->check(positive_number());
  CLI::Option* from =
      add_number_option(*cmd, "--from", flags->from, "First plan time shown, s (default 0)");
  CLI::Option* to = add_number_option(*cmd, "--to", flags->to,
                                      "Last plan time shown, s (default the plan's end)");
  add_number_option(*cmd, "--at", flags->at, "Write only the frame at this plan time, s, as a PNG")
      ->excludes(from)
      ->excludes(to);
  cmd->add_option("--labels", flags->labels,
                  "Agent id labels where they fit: on (default) or off; an agent in a\n"
                  "violation showing, selected or followed is labelled either way (beside\n"
                  "its disk when the label does not fit inside)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--goals", flags->goals,
                  "Goal marks: plain crosses (default) or labelled with their agent's id")
      ->check(CLI::IsMember({"plain", "labelled"}));
  add_number_option(*cmd, "--trails", flags->trails,
                    "Trail behind each agent, plan seconds (default 0: none)")
      ->check(non_negative_number());
  cmd->add_option(
      "--report", flags->report,
      "A validation report (mapfkc.report): ring each violation while it lasts, coloured by "
      "class, and describe it in a panel below the map");
  cmd->add_option("--sheet", flags->sheet,
                  "With --report: write a .png sheet of the violation episodes (collisions first) "
                  "instead of a video")
      ->excludes(out);
  flags->import.add_to(*cmd);
  flags->model.add_to(*cmd);
  cmd->footer(import_formats_help());
  cmd->callback([flags, out, &exit_code] {
    if (flags->sheet.empty() && out->count() == 0)
      throw CLI::RequiredError("--output (or --sheet with --report)");
    exit_code = run_render(*flags);
  });
}

}  // namespace mapfkc::cli
