// Reading the XML logs of Continuous-CBS (PathPlanning/Continuous-CBS) on
// grids: `<root><log><agent number="N"><path><section start_i start_j goal_i
// goal_j duration/>…`, i the row and j the column, moves at unit speed on
// 2^k-connected grids (any angle), a section with start = goal a wait. Its
// kinematic branch's `start.x/start.y/start.heading` sections are read too.
#pragma once

#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::import {

/// CCBS's default agent radius, sqrt(2)/4 (its CN_AGENT_SIZE).
inline constexpr double kCcbsRadius = std::numbers::sqrt2 / 4.0;

/// The log as a mapfkc plan with CCBS's model: radius sqrt(2)/4 (or the
/// agent's `size`), v_max 1 (or its `movespeed`), a_max and d_max
/// unlimited, turn_time 0 (or 0.5/`rotationspeed` where the log carries
/// headings). Starts and goals come from the task's `<agent start_i …/>`
/// copied into the log, by position. `map` is the --map map; without it the
/// log's own `<map>` is used. An agent without sections whose start differs
/// from its goal is listed in `planner.without_path` (and kept at its start).
/// InputError ("line L, column C (/root/log/agent[2]/path/section[3])") on
/// malformed XML, missing attributes, broken section chains.
Plan parse_ccbs_log(std::string_view text, const std::string& file,
                    const std::optional<MapRef>& map);
Plan read_ccbs_log(const std::filesystem::path& path,
                   const std::optional<std::filesystem::path>& map_file);

/// True when `head` looks like a Continuous-CBS log.
bool looks_like_ccbs_log(std::string_view head);

}  // namespace mapfkc::import
