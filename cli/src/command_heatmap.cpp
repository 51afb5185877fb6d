// `mapfkc heatmap`: where a plan is congested, as a PNG: per cell, the
// seconds it is swept by some agent (or that agents stand waiting in it),
// over the map with a labelled colour bar. Reads mapfkc plans or, with
// --import, a foreign plan directly, as render and chart do.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "import_flags.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/render/heatmap.hpp"

namespace mapfkc::cli {
namespace {

struct HeatmapFlags {
  std::string plan;
  std::string out;
  std::string what = "occupancy";
  std::string size;  // empty: the map's aspect within 1920x1080
  std::optional<int> cell_px;
  ImportFlags import;  // a foreign plan, drawn directly
  ModelFlags model;
};

int run_heatmap(const HeatmapFlags& f) {
  render::HeatmapOptions options;
  options.what =
      f.what == "waiting" ? render::HeatmapQuantity::waiting : render::HeatmapQuantity::occupancy;
  if (!f.size.empty()) {
    if (f.cell_px) throw InputError("--size", "", "give --size or --cell-px, not both");
    std::tie(options.max_width, options.max_height) = parse_size(f.size, "--size");
    options.exact_size = true;
  }
  options.cell_px = f.cell_px;
  Plan plan = f.import.load(f.plan);
  apply_model_flags(f.model, plan);
  const HeatmapInfo info = render::render_heatmap(plan, options, f.out);
  const std::string busiest = fixed_decimals(info.max_seconds, 2);
  std::cout << "wrote " << f.out << ": " << f.what << " heatmap, " << info.width << "x"
            << info.height << ", busiest cell " << busiest << " s\n";
  return 0;
}

}  // namespace

void add_heatmap_command(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<HeatmapFlags>();
  CLI::App* cmd = app.add_subcommand(
      "heatmap",
      "Congestion of a plan as a PNG: per cell, the seconds it is swept by some agent's\n"
      "disk (--what occupancy) or that agents stand waiting in it (--what waiting: a\n"
      "wait or a turn in place). Exact: each motion piece adds the times its disk\n"
      "enters and leaves each cell. An agent counts from its first state until it\n"
      "reaches its goal for good (its last arrival there; its last state if it ends\n"
      "elsewhere): parking at the goal, as imported plans do to the makespan, is not\n"
      "congestion. Two agents in a cell at once count once.");
  cmd->add_option("plan", flags->plan,
                  "The plan (mapfkc.plan); with --import, the foreign plan file")
      ->required();
  cmd->add_option("-o,--output", flags->out, "Output .png")->required();
  cmd->add_option("--what", flags->what, "occupancy (default) or waiting")
      ->check(CLI::IsMember({"occupancy", "waiting"}));
  cmd->add_option("--size", flags->size,
                  "Picture size WxH in pixels, 16 to 8192 a side, exactly: the map fitted and\n"
                  "centred in it (default: the map's aspect within 1920x1080)");
  add_number_option(*cmd, "--cell-px", flags->cell_px,
                    "Pixels per cell instead of fitting (the picture takes the map's size)")
      ->check(whole_number_in(1, 512));
  flags->import.add_to(*cmd);
  flags->model.add_to(*cmd);
  cmd->footer(import_formats_help());
  cmd->callback([flags, &exit_code] { exit_code = run_heatmap(*flags); });
}

}  // namespace mapfkc::cli
