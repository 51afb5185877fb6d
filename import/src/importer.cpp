#include "mapfkc/import/importer.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "mapfkc/format/file_io.hpp"
#include "mapfkc/format/input_error.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/text_lines.hpp"
#include "mapfkc/import/aasipp_import.hpp"
#include "mapfkc/import/ccbs_import.hpp"
#include "mapfkc/import/lacam_import.hpp"
#include "mapfkc/import/libmrp_import.hpp"
#include "mapfkc/import/lorr_import.hpp"
#include "mapfkc/import/map_file.hpp"
#include "mapfkc/import/paths_import.hpp"
#include "mapfkc/import/tracker_import.hpp"

namespace mapfkc {
namespace {

/// A map is needed by every grid format that does not carry its own.
MapRef required_map(const ImportOptions& options, std::string_view kind) {
  if (!options.map) {
    throw InputError("--map", "", "an imported " + std::string(kind) + " plan needs --map FILE");
  }
  return read_map_file(*options.map);
}

/// What mapfkc writes, it reads: an imported plan whose times, coordinates
/// or speeds lie beyond a plan's own bounds (limits::kMaxStateMagnitude,
/// e.g. a long Tracker plan at --dt 1e6) is refused here rather than
/// written into a plan or report that `validate` then refuses.
Plan within_bounds(Plan plan, const std::filesystem::path& file) {
  for (const PlanAgent& agent : plan.agents) {
    for (const State& s : agent.states) {
      for (const auto& [value, what] : {std::pair{s.t, "time"}, std::pair{s.x, "x"},
                                        std::pair{s.y, "y"}, std::pair{s.v, "speed"}}) {
        if (std::isfinite(value) && std::abs(value) <= limits::kMaxStateMagnitude) continue;
        std::ostringstream text;
        text << "agent " << agent.id << " reaches a " << what << " of " << value
             << ", beyond a plan's limit of " << limits::kMaxStateMagnitude;
        if (std::string_view(what) == "time") text << " s (a smaller --dt may fit)";
        throw InputError(file.string(), "", text.str());
      }
    }
  }
  return plan;
}

bool lacam_recognises(std::string_view head) {
  return head.find("solution=") != std::string_view::npos || head.rfind("agents=", 0) == 0 ||
         head.rfind("0:(", 0) == 0;
}

Plan lacam_read(const std::filesystem::path& file, const ImportOptions& options) {
  return within_bounds(
      read_lacam_solution(file, required_map(options, "lacam"), options.dt_or_default()), file);
}

Plan lorr_read(const std::filesystem::path& file, const ImportOptions& options) {
  return within_bounds(read_lorr_output(file, required_map(options, "LoRR"),
                                        options.dt_or_default(), options.lorr_paths),
                       file);
}

Plan tracker_read(const std::filesystem::path& file, const ImportOptions& options) {
  if (!options.scen) {
    throw InputError("--scen", "",
                     "an imported MAPF Tracker plan needs --scen FILE.scen (its starts and goals)");
  }
  return within_bounds(
      read_tracker_solution(file, required_map(options, "MAPF Tracker"), *options.scen,
                            options.scen_agents, options.dt_or_default()),
      file);
}

Plan libmrp_read(const std::filesystem::path& file, const ImportOptions& options) {
  if (!options.map) {
    throw InputError("--map", "",
                     "an imported libmrp schedule needs --map (its input YAML or a map)");
  }
  return within_bounds(read_lmrp_schedule(file, *options.map, options.dt_or_default()), file);
}

Plan ccbs_read(const std::filesystem::path& file, const ImportOptions& options) {
  return within_bounds(read_ccbs_log(file, options.map), file);
}

Plan aasipp_read(const std::filesystem::path& file, const ImportOptions& options) {
  return within_bounds(read_aasipp_log(file, options.map), file);
}

Plan paths_read(const std::filesystem::path& file, const ImportOptions& options) {
  if (!options.map) throw InputError("--map", "", "an imported eecbs paths file needs --map FILE");
  return within_bounds(read_agent_paths(file, read_map_file(*options.map), options.dt_or_default()),
                       file);
}

constexpr std::array kImporters{
    Importer{"lacam",
             "Kei18's lacam, lacam3 and pibt2: key=value lines, then t:(x,y),… per timestep;\n"
             "(x,y,X_PLUS) tokens add orientations (a quarter turn per timestep)",
             lacam_recognises, lacam_read},
    Importer{"lorr",
             "League of Robot Runners start-kit output JSON (PlanViz input), 2023, 2024 and\n"
             "2026 generations, action models MAPF_T (F/R/C/W) and MAPF (U/D/L/R/W)",
             lorr_recognises, lorr_read},
    Importer{"libmrp",
             "libMultiRobotPlanning's output YAML (schedule: agentN: [{x, y, t}]); "
             "--map its input YAML or a map",
             looks_like_lmrp_schedule, libmrp_read},
    Importer{"ccbs", "Continuous-CBS XML log (<section start_i start_j goal_i goal_j duration>)",
             looks_like_ccbs_log, ccbs_read},
    Importer{"aasipp", "AA-SIPP-m XML log (agents with size, movespeed, rotationspeed)",
             looks_like_aasipp_log, aasipp_read},
    Importer{"eecbs",
             "EECBS, CBSH2-RTC, PBS, MAPF-LNS(2) paths (Agent 0: (row,col)->(row,col)->...)",
             looks_like_agent_paths, paths_read},
    Importer{"tracker",
             "MAPF Tracker solution_plan (results CSV or one u/d/l/r/w run-length string per\n"
             "line, e.g. 5r2d3w), starting from --scen's first agents",
             tracker_recognises, tracker_read},
};

std::string known_names() {
  std::string names;
  for (const Importer& importer : kImporters) {
    if (!names.empty()) names += ", ";
    names += importer.name;
  }
  return names + ", auto";
}

}  // namespace

std::span<const Importer> importers() { return kImporters; }

void check_timestep(double dt_s, const std::string& where) {
  if (std::isfinite(dt_s) && dt_s >= import_defaults::kMinDt && dt_s <= import_defaults::kMaxDt)
    return;
  std::ostringstream text;
  text << "the timestep dt must be between " << import_defaults::kMinDt << " and "
       << import_defaults::kMaxDt << " seconds, found " << dt_s;
  throw InputError(where, "", text.str());
}

const Importer& find_importer(std::string_view name, const std::string& flag) {
  for (const Importer& importer : kImporters) {
    if (importer.name == name) return importer;
  }
  throw InputError(flag, "",
                   "unknown format '" + std::string(name) + "' (known: " + known_names() + ")");
}

const Importer& detect_importer(const std::filesystem::path& file) {
  const std::string bytes = read_file_head(file, 4096);
  const std::string_view head = without_utf8_bom(bytes);
  for (const Importer& importer : kImporters) {
    if (importer.recognises(head)) return importer;
  }
  throw InputError(file.string(), "",
                   "--import auto recognises none of the known formats (" + known_names() +
                       "); name it with --import KIND");
}

}  // namespace mapfkc
