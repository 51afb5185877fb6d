// A MAPFKC problem: map, agent model and agents in priority order
// (formats.md, "Instance: mapfkc.instance v1"; MovingAI .scen also read).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/format/model.hpp"

namespace mapfkc {

struct InstanceAgent {
  int id = 0;
  Cell start;
  int heading_deg = kHeadingEast;  // 0, 90, 180 or 270
  Cell goal;
  std::optional<Model> model;  // overrides the instance's model
};

struct Instance {
  MapRef map;
  Model model;
  std::vector<InstanceAgent> agents;  // priority order, first is highest

  const Model& model_of(const InstanceAgent& agent) const {
    return agent.model ? *agent.model : model;
  }
};

inline constexpr std::string_view kInstanceFormat = "mapfkc.instance";

/// Reads a mapfkc.instance; refuses malformed files and unplannable
/// instances (starts/goals off the map or blocked, shared starts or goals).
Instance read_instance(const std::filesystem::path& path);
/// The same from text; `path` names the file and anchors a relative map path.
Instance parse_instance(std::string_view text, const std::filesystem::path& path);
std::string format_instance(const Instance& instance, const std::filesystem::path& out_path);
void write_instance(const Instance& instance, const std::filesystem::path& out_path);

/// Options for turning a MovingAI .scen into an instance.
struct ScenOptions {
  std::optional<std::filesystem::path> map_file;  // default: the map named in the .scen
  std::size_t max_agents = 0;                     // 0 = all entries
  std::optional<std::uint64_t> heading_seed;      // random headings; default all east
  Model model;
};
Instance read_scen_instance(const std::filesystem::path& scen_path, const ScenOptions& options);

/// Reads .json instances and .scen scenarios by extension.
Instance read_any_instance(const std::filesystem::path& path, const ScenOptions& scen_options);

/// The checks read_instance makes on the agents, for instances built in code.
/// Throws InputError naming `file`.
void check_instance_agents(const Instance& instance, const std::string& file);

}  // namespace mapfkc
