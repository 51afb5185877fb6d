// Reading the solution files of Kei18's lacam / lacam3 / pibt2 (`key=value`
// lines, then `solution=`, then one `t:(x,y),(x,y),…` line per timestep; x the
// column, y the row) and writing them as a mapfkc plan: each timestep lasts
// dt seconds, moves run at 1/dt with speed jumps at starts and stops and
// instant turns (formats.md, "Speed jump" and "Instant turn"); with
// orientations ((x,y,X_PLUS) tokens) turns take their timestep.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::import {

/// The classical plan as a mapfkc plan. Its model is the classical one:
/// radius defaults::kClassicalRadius, v_max 1/dt, a_max and d_max
/// unlimited, turn_time 0 (dt when the file writes orientations), so that
/// the validator judges it against the real limits given on its command line.
/// Without orientations a turn falls in the wait before the next move when
/// there is one (the robot may turn while it waits); otherwise it is instant.
/// With Kei18's (x,y,X_PLUS) tokens a change of orientation is a turn over
/// its timestep. The solution may become at most limits::kMaxImportStates
/// states (each position counted as four while reading).
/// InputError ("line L, column C") on unknown line shapes, an agent count
/// that differs between lines, a jump of more than one cell between
/// consecutive timesteps, or a position outside the map.
Plan parse_lacam_solution(std::string_view text, const std::string& file, const MapRef& map,
                          double dt_s);
Plan read_lacam_solution(const std::filesystem::path& path, const MapRef& map, double dt_s);

/// The value of the header's `map_file=` line (before `solution=`), as
/// written: lacam writes the map's path as it was given to it. Nothing when
/// the header has none or the text is not a lacam header.
std::optional<std::string> lacam_map_file(std::string_view text);

}  // namespace mapfkc::import
