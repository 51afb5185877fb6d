// The map of an imported plan, whatever the planner that made it reads:
// a MovingAI `.map`, the XML grid of Continuous-CBS and AA-SIPP-m
// (`<root><map><grid><row>0 1 0…</row>…`) or libMultiRobotPlanning's input
// YAML (`map: {dimensions, obstacles}`), recognised by content.
#pragma once

#include <filesystem>
#include <string_view>

#include "mapfkc/format/map_ref.hpp"

namespace mapfkc::import {

enum class MapFileKind { movingai, xml_grid, lmrp_yaml };

/// Which kind of map `text` is: XML when it starts with '<', MovingAI when
/// its first word is `type`, otherwise the YAML input.
MapFileKind map_file_kind(std::string_view text);

/// Reads the map. A MovingAI map keeps its path (a plan written later names
/// it); the others are embedded in the plan. InputError as each reader says.
MapRef read_map_file(const std::filesystem::path& path);

}  // namespace mapfkc::import
