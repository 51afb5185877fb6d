#include "mapfkc/import/importer.hpp"

#include <array>
#include <cmath>

#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/movingai.hpp"
#include "mapfkc/format/text_lines.hpp"
#include "mapfkc/import/aasipp_import.hpp"
#include "mapfkc/import/ccbs_import.hpp"
#include "mapfkc/import/lacam_import.hpp"
#include "mapfkc/import/libmrp_import.hpp"
#include "mapfkc/import/lorr_import.hpp"
#include "mapfkc/import/map_file.hpp"
#include "mapfkc/import/paths_import.hpp"
#include "mapfkc/import/tracker_import.hpp"

namespace mapfkc::import {
namespace {

/// An option as the caller spells it: "--map" on the command line, "map"
/// from Python; with `value`, as given: "--map FILE", "map=FILE".
std::string option_name(const ImportOptions& options, const char* name) {
  return options.keyword_names ? std::string(name) : "--" + std::string(name);
}
std::string option_with(const ImportOptions& options, const char* name, const char* value) {
  return option_name(options, name) + (options.keyword_names ? "=" : " ") + value;
}
std::string map_option(const ImportOptions& options) { return option_with(options, "map", "FILE"); }

/// A map is needed by every grid format that does not carry its own.
MapRef required_map(const ImportOptions& options, std::string_view kind) {
  if (!options.map) {
    throw InputError(option_name(options, "map"), "",
                     "an imported " + std::string(kind) + " plan needs " + map_option(options));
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
        std::string text = "agent " + std::to_string(agent.id) + " reaches a " + what + " of " +
                           message_number(value) + ", beyond a plan's limit of " +
                           message_number(limits::kMaxStateMagnitude);
        if (std::string_view(what) == "time") text += " s (a smaller --dt may fit)";
        throw InputError(file.string(), "", text);
      }
    }
  }
  return plan;
}

/// Warns when `given` has another file name than the map the plan's file
/// names: the plan was probably made on another map, and its verdict here
/// (obstacles, out of bounds) would say so without saying why.
void warn_unless_same_map(const ImportOptions& options, const std::filesystem::path& file,
                          const std::string& what, const std::string& named,
                          const std::filesystem::path& given) {
  const std::string named_file = std::filesystem::path(named).filename().string();
  if (!options.warn || named_file.empty() || named_file == given.filename().string()) return;
  options.warn(printable(file.string(), 200) + " names " + what + printable(named, 200) +
               ", the map given is " + printable(given.string(), 200) +
               ": the plan may not be of this map");
}

/// lacam's `map_file=`, found from the solution's folder: the path as
/// written, else its file name beside the solution (lacam writes the path it
/// was given, relative to where it ran).
std::filesystem::path lacam_named_map(const std::filesystem::path& file, const std::string& named,
                                      const ImportOptions& options) {
  const std::filesystem::path folder = file.parent_path();
  const std::filesystem::path as_written = folder / named;
  if (std::filesystem::is_regular_file(as_written)) return as_written;
  const std::filesystem::path beside = folder / std::filesystem::path(named).filename();
  if (std::filesystem::is_regular_file(beside)) return beside;
  throw InputError(file.string(), "map_file",
                   "names the map " + printable(named, 200) + ", which is not at " +
                       printable(as_written.string(), 200) + "; give the map with " +
                       map_option(options));
}

bool lacam_recognises(std::string_view head) {
  return head.find("solution=") != std::string_view::npos || head.rfind("agents=", 0) == 0 ||
         head.rfind("0:(", 0) == 0;
}

Plan lacam_read(const std::filesystem::path& file, const ImportOptions& options) {
  const std::string text = read_text_file(file);
  const std::optional<std::string> named = lacam_map_file(text);
  MapRef map;
  if (options.map) {
    map = read_map_file(*options.map);
    if (named) warn_unless_same_map(options, file, "map_file=", *named, *options.map);
  } else if (named) {
    map = read_map_file(lacam_named_map(file, *named, options));
  } else {
    throw InputError(
        option_name(options, "map"), "",
        "an imported lacam plan needs " + map_option(options) + " (its header has no map_file=)");
  }
  return within_bounds(parse_lacam_solution(text, file.string(), map, options.dt_or_default()),
                       file);
}

Plan lorr_read(const std::filesystem::path& file, const ImportOptions& options) {
  return within_bounds(read_lorr_output(file, required_map(options, "LoRR"),
                                        options.dt_or_default(), options.lorr_paths),
                       file);
}

Plan tracker_read(const std::filesystem::path& file, const ImportOptions& options) {
  if (!options.scen) {
    throw InputError(option_name(options, "scen"), "",
                     "an imported MAPF Tracker plan needs " +
                         option_with(options, "scen", "FILE.scen") + " (its starts and goals)");
  }
  const MapRef map = required_map(options, "MAPF Tracker");
  if (const std::vector<ScenEntry> scen = read_scen(*options.scen); !scen.empty())
    warn_unless_same_map(options, *options.scen, "the map ", scen.front().map_name, *options.map);
  return within_bounds(
      read_tracker_solution(file, map, *options.scen, options.scen_agents, options.dt_or_default()),
      file);
}

Plan libmrp_read(const std::filesystem::path& file, const ImportOptions& options) {
  if (!options.map) {
    throw InputError(
        option_name(options, "map"), "",
        "an imported libmrp schedule needs " + map_option(options) + " (its input YAML or a map)");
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
  if (!options.map)
    throw InputError(option_name(options, "map"), "",
                     "an imported eecbs paths file needs " + map_option(options));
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
  if (std::isfinite(dt_s) && dt_s >= defaults::kMinDt && dt_s <= defaults::kMaxDt) return;
  throw InputError(where, "",
                   "the timestep dt must be between " + message_number(defaults::kMinDt) + " and " +
                       message_number(defaults::kMaxDt) + " seconds, found " +
                       message_number(dt_s));
}

const Importer& find_importer(std::string_view name, const std::string& flag) {
  for (const Importer& importer : kImporters) {
    if (importer.name == name) return importer;
  }
  throw InputError(flag, "",
                   "unknown format '" + std::string(name) + "' (known: " + known_names() + ")");
}

std::optional<std::string> foreign_file_hint(const std::filesystem::path& file) {
  std::string bytes;
  try {
    bytes = read_file_head(file, 4096);
  } catch (const InputError&) {
    return std::nullopt;  // the reader's own message says why
  }
  const std::string_view head = without_utf8_bom(bytes);
  const std::vector<std::string_view> first = split_words(head.substr(0, head.find('\n')));
  if (!first.empty() && first.front() == "version" && file.extension() == ".scen") {
    return "a MovingAI scenario (.scen), not a plan: `mapfkc plan --instance FILE.scen` plans "
           "it, and --import tracker --scen FILE.scen reads a MAPF Tracker solution of it";
  }
  if (map_file_kind(head) == MapFileKind::movingai) {
    return "a MovingAI map, not a plan: give it with --map FILE.map beside an imported plan "
           "(or name it in a plan's \"map\")";
  }
  for (const Importer& importer : kImporters) {
    if (importer.recognises(head)) {
      return "not a mapfkc plan; it looks like a " + std::string(importer.name) +
             " file: read it with --import " + std::string(importer.name) + " (or --import auto)";
    }
  }
  return std::nullopt;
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

}  // namespace mapfkc::import
