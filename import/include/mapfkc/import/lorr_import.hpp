// Reading the output JSON of the League of Robot Runners start-kit (PlanViz's
// input), all three generations: 2023 (no "version"), "2024 LoRR" (the same
// paths; schedule and task fields ignored) and "2026 LoRR" (run-length
// segments per tick, agentMaxCounter ticks per action). The actions are
// replayed from "start" as the start-kit's action model executes them and
// written as a mapfkc plan (docs/formats.md, "League of Robot Runners").
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/import/importer.hpp"

namespace mapfkc::import {

/// What a LoRR file says about its own rules, for the plan's metadata.
enum class LorrGeneration { y2023, y2024, y2026 };

/// The plan under the start-kit's own assumptions: radius
/// defaults::kClassicalRadius, v_max 1/dt, a_max and d_max unlimited,
/// turn_time dt for "MAPF_T" (a quarter turn per action) and 0 for "MAPF".
/// One action (a cell forward or a quarter turn) lasts dt seconds; in 2026
/// files a tick lasts dt/agentMaxCounter. InputError with the JSON pointer
/// (and the character within a path string) on anything else.
Plan parse_lorr_output(std::string_view text, const std::string& file, const MapRef& map,
                       double dt_s, LorrPaths paths);
Plan read_lorr_output(const std::filesystem::path& path, const MapRef& map, double dt_s,
                      LorrPaths paths);

/// True when the first bytes look like a LoRR output file.
bool lorr_recognises(std::string_view head);

}  // namespace mapfkc::import
