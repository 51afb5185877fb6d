// `mapfkc generate map|instance`: the paper's warehouse maps and paper-style
// instances (Setup section).
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/instance.hpp"
#include "mapfkc/format/movingai.hpp"
#include "mapfkc/generate/instance_generator.hpp"
#include "mapfkc/generate/octile_search.hpp"
#include "mapfkc/generate/warehouse_map.hpp"

namespace mapfkc::cli {
namespace {

struct MapFlags {
  std::string preset;
  std::string blocks;
  std::string block_size;
  std::optional<int> aisle;
  std::string size;
  std::string out;
};

generate::WarehouseLayout layout_from(const MapFlags& f) {
  if (!f.preset.empty()) {
    if (!f.blocks.empty() || !f.block_size.empty() || f.aisle || !f.size.empty()) {
      throw InputError("--preset", "",
                       "a preset takes no --blocks, --block-size, --aisle or --size");
    }
    if (auto layout = generate::warehouse_preset(f.preset)) return *layout;
    throw InputError("--preset", "", "unknown preset '" + f.preset + "' (map1, map2 or map3)");
  }
  if (f.blocks.empty() || f.block_size.empty() || (!f.aisle && f.size.empty())) {
    throw InputError("generate map", "",
                     "give --preset, or --blocks NxM --block-size WxH and --aisle K or --size WxH");
  }
  if (f.aisle && !f.size.empty())
    throw InputError("--size", "", "give --aisle or --size, not both");
  const auto [nx, ny] = parse_size(f.blocks, "--blocks");
  const auto [bw, bh] = parse_size(f.block_size, "--block-size");
  if (f.aisle) {
    if (*f.aisle < 1)
      throw InputError("--aisle", "", "must be at least 1, found " + std::to_string(*f.aisle));
    return generate::layout_with_aisle(nx, ny, bw, bh, *f.aisle);
  }
  const auto [w, h] = parse_size(f.size, "--size");
  return generate::WarehouseLayout{nx, ny, bw, bh, w, h};
}

void add_map_command(CLI::App& generate, int& exit_code) {
  auto flags = std::make_shared<MapFlags>();
  CLI::App* cmd = generate.add_subcommand(
      "map", "Write a warehouse map (.map): the paper's presets or a general block layout");
  cmd->add_option("--preset", flags->preset,
                  "map1 (24x46), map2 (46x142) or map3 (66x352), as in the paper");
  cmd->add_option("--blocks", flags->blocks, "Blocks across x down, e.g. 5x5");
  cmd->add_option("--block-size", flags->block_size, "Block width x height in cells, e.g. 5x2");
  add_number_option(*cmd, "--aisle", flags->aisle,
                    "Aisle width in cells around every block (sets the size)");
  cmd->add_option("--size", flags->size, "Map width x height in cells (aisles spread evenly)");
  cmd->add_option("-o,--output", flags->out, "Output .map file")->required();
  cmd->callback([flags, &exit_code] {
    const Grid grid = generate::warehouse_map(layout_from(*flags));
    write_movingai_map(grid, flags->out);
    std::cout << "wrote " << flags->out << " (" << grid.width() << "x" << grid.height() << ")\n";
    exit_code = 0;
  });
}

struct InstanceFlags {
  std::string map;
  int agents = 0;
  std::uint64_t seed = 1;
  ModelFlags model;
  std::string out;
  std::string format = "instance";
};

/// The instance as MovingAI scenario lines, in priority order; the optimal
/// lengths by one A* search per agent over the cells between its ends.
std::vector<ScenEntry> scen_entries(const Instance& instance, const std::string& map_file) {
  std::vector<ScenEntry> entries;
  const Grid& grid = instance.map.grid;
  generate::OctileSearch search(grid);
  for (const InstanceAgent& a : instance.agents) {
    ScenEntry e;
    e.map_name = std::filesystem::path(map_file).filename().string();
    e.map_width = grid.width();
    e.map_height = grid.height();
    e.start = a.start;
    e.goal = a.goal;
    e.optimal_length = search.length(a.start, a.goal);
    e.bucket = e.optimal_length < 0 ? 0 : static_cast<int>(e.optimal_length / 4.0);
    entries.push_back(e);
  }
  return entries;
}

void add_instance_command(CLI::App& generate, int& exit_code) {
  auto flags = std::make_shared<InstanceFlags>();
  CLI::App* cmd = generate.add_subcommand(
      "instance",
      "Write a paper-style mapfkc.instance: each agent starts or ends at a pod or a station,\n"
      "random headings, distinct starts and goals, always well-formed");
  cmd->add_option("--map", flags->map, "The .map file")->required();
  add_number_option(*cmd, "--agents", flags->agents, "Number of agents")
      ->required()
      ->check(positive_whole_number());
  add_number_option(*cmd, "--seed", flags->seed, "Random seed; the same seed gives the same bytes")
      ->check(seed_number())
      ->capture_default_str();
  flags->model.add_to(*cmd);
  cmd->add_option("-o,--output", flags->out, "Output .json file (.scen with --format scen)")
      ->required();
  cmd->add_option("--format", flags->format,
                  "instance (default: mapfkc.instance JSON) or scen (a MovingAI .scen naming\n"
                  "the .map by its file name: write it beside the .map; headings and the\n"
                  "model are not part of the format)")
      ->check(CLI::IsMember({"instance", "scen"}));
  cmd->footer(
      "Model defaults (the paper's first setting): v_max 2 m/s, a_max = d_max = 1 m/s^2,\n"
      "radius 0.5 m, turn_time 1 s per 90 degrees.");
  cmd->callback([flags, &exit_code] {
    generate::InstanceSpec spec;
    spec.agents = flags->agents;
    spec.seed = flags->seed;
    spec.model = flags->model.apply(Model{});
    const Instance instance = generate::generate_instance(map_ref_from_file(flags->map), spec);
    if (flags->format == "scen") {
      write_scen(scen_entries(instance, flags->map), flags->out);
    } else {
      write_instance(instance, flags->out);
    }
    std::cout << "wrote " << flags->out << " (" << instance.agents.size() << " agents on "
              << instance.map.grid.width() << "x" << instance.map.grid.height() << ")\n";
    exit_code = 0;
  });
}

}  // namespace

void add_generate_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd =
      app.add_subcommand("generate", "Generate warehouse maps and paper-style instances");
  cmd->require_subcommand(1);
  add_map_command(*cmd, exit_code);
  add_instance_command(*cmd, exit_code);
}

}  // namespace mapfkc::cli
