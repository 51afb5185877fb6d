// Reading the paths files of Jiaoyang Li's planners (EECBS, CBSH2-RTC, PBS,
// MAPF-LNS, MAPF-LNS2): one line per agent, `Agent 0: (r,c)->(r,c)->…`
// (also `Agent 0:(r,c)…`), one vertex per timestep, (r,c) = (row, column),
// a wait repeating the cell, an optional trailing `->`.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::import {

/// The paths as a mapfkc plan with the classical model (radius
/// defaults::kClassicalRadius: vertex and swap conflicts forbidden, following allowed; v_max
/// 1/dt, a_max and d_max unlimited, turn_time 0); each agent's goal is its
/// last cell. InputError ("line L, column C") on other line shapes, a
/// repeated agent, a jump of more than one cell, a cell outside the map.
Plan parse_agent_paths(std::string_view text, const std::string& file, const MapRef& map,
                       double dt_s);
Plan read_agent_paths(const std::filesystem::path& path, const MapRef& map, double dt_s);

/// True when `head` starts like such a paths file.
bool looks_like_agent_paths(std::string_view head);

}  // namespace mapfkc::import
