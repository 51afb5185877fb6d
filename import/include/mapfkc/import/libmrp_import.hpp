// whoenig/libMultiRobotPlanning's YAML files: the input (`map: {dimensions:
// [w, h], obstacles: [[x, y], …]}`, `agents: [{name, start, goal}]`) and the
// output schedule (`schedule: {agentN: [{x, y, t}, …]}`). x is the column and
// y the row, as its MovingAI converter writes them; a time jump between two
// entries is a wait in the first cell followed by a one-step move.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::import {

struct LmrpAgent {
  std::string name;  // "agentN"
  Cell start;
  Cell goal;
};

/// The input file: the grid (obstacles '@', free '.') and its agents.
struct LmrpInput {
  Grid grid;
  std::vector<LmrpAgent> agents;
};

/// InputError ("line L, column C") on YAML errors, missing or mistyped
/// fields, obstacles or agents outside the map.
LmrpInput parse_lmrp_input(std::string_view text, const std::string& file);
LmrpInput read_lmrp_input(const std::filesystem::path& path);

/// The schedule as a mapfkc plan with the classical model (radius
/// defaults::kClassicalRadius: vertex and swap conflicts forbidden, following allowed;
/// v_max 1/dt, a_max and d_max unlimited, turn_time 0). `agents` (from the
/// input file, may be empty) give each agent's start and goal. An agent whose
/// schedule is empty (`agentN: []`, libMultiRobotPlanning's mark of an agent
/// it could not plan) is listed in the plan's `planner.without_path`; when its
/// start is known it stays in the plan, parked at its start, so that the
/// validator reports its unreached goal, otherwise it is left out.
/// InputError on names that are not agentN, duplicates, times that do not
/// increase, jumps of more than one cell, positions outside the map.
Plan parse_lmrp_schedule(std::string_view text, const std::string& file, const MapRef& map,
                         const std::vector<LmrpAgent>& agents, double dt_s);
/// Reads the schedule; `map_file` is a .map, an XML grid or the input YAML
/// (whose agents then give starts and goals).
Plan read_lmrp_schedule(const std::filesystem::path& path, const std::filesystem::path& map_file,
                        double dt_s);

/// True when `head` looks like a libMultiRobotPlanning schedule.
bool looks_like_lmrp_schedule(std::string_view head);

}  // namespace mapfkc::import
