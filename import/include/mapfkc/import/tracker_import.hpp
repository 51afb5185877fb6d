// Reading the MAPF Tracker's solution plans (tracker.pathfinding.ai): per
// agent a run-length string of u/d/l/r/w moves (e.g. "5r2d3w"; u = row − 1),
// starting from the first N agents of the MovingAI .scen. Accepted as the
// results CSV users download (columns map_name, scen_type, type_id, agents,
// …, solution_plan; or the single-instance CSV with a "path" column), or as
// plain text with one string per line (docs/formats.md, "MAPF Tracker").
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/format/movingai.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::import {

/// Which row of a results CSV to take: the one whose agents column equals
/// `agents` (when given) and whose scen_type/type_id match `scen_name`
/// ("random-32-32-20-random-1.scen" → random, 1) when the CSV has them.
struct TrackerSelection {
  std::optional<int> agents;
  std::string scen_name;
};

/// The classical plan (radius defaults::kClassicalRadius, v_max 1/dt,
/// unlimited acceleration, turn_time 0). InputError ("line L, column C") on
/// unknown letters, a count of agents that disagrees with the scenario, no
/// matching row, or a move off the map.
Plan parse_tracker_solution(std::string_view text, const std::string& file, const MapRef& map,
                            const std::vector<ScenEntry>& scen, const TrackerSelection& select,
                            double dt_s);
Plan read_tracker_solution(const std::filesystem::path& path, const MapRef& map,
                           const std::filesystem::path& scen, std::optional<int> agents,
                           double dt_s);

/// True for a results CSV or for text made only of run-length motions.
bool tracker_recognises(std::string_view head);

}  // namespace mapfkc::import
