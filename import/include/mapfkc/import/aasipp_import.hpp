// Reading the XML logs of AA-SIPP-m (PathPlanning/AA-SIPP-m): per agent
// `<agent id start.x start.y [start.heading] goal.x goal.y [goal.heading]
// size movespeed rotationspeed><path pathfound><section start.x start.y
// [start.heading] goal.x goal.y [goal.heading] duration/>…`; x the column, y
// the row, headings counter-clockwise from +x with y up, rotationspeed 1.0 =
// 180 degrees per time unit. Any-angle moves and in-place rotating sections.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::import {

/// The log as a mapfkc plan, each agent with its own model where they
/// differ: radius `size`, v_max `movespeed`, a_max and d_max unlimited,
/// turn_time 0.5/`rotationspeed` seconds per 90 degrees when the log carries
/// headings (AA-SIPP-m's planforturns), else 0. Moves face their direction
/// of travel and in-place sections turn towards the next move (the log's
/// own intermediate headings are not trusted: see docs/formats.md). An agent
/// with `pathfound="false"` stays at its start and is listed in
/// `planner.without_path`. `map` is the --map map; without it the log's own
/// `<map>` (copied there at AA-SIPP-m's highest log level) is used.
Plan parse_aasipp_log(std::string_view text, const std::string& file,
                      const std::optional<MapRef>& map);
Plan read_aasipp_log(const std::filesystem::path& path,
                     const std::optional<std::filesystem::path>& map_file);

/// True when `head` looks like an AA-SIPP-m log.
bool looks_like_aasipp_log(std::string_view head);

}  // namespace mapfkc::import
