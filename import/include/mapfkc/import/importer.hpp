// The registry of foreign plan formats that `--import KIND` reads (lacam,
// LoRR, libMultiRobotPlanning, …): one table entry per format, so that a new
// format is one header/source pair and one line in importer.cpp. Each
// importer returns a mapfkc plan whose model is the one its source assumed.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "mapfkc/format/plan.hpp"

namespace mapfkc::import {

/// Import defaults and tolerances, in one place (docs/formats.md, "Imported plans").
namespace defaults {
inline constexpr double kDt = 1.0;      // s per timestep (or per action) unless --dt says
inline constexpr double kMinDt = 1e-6;  // s; shorter timesteps are refused
inline constexpr double kMaxDt = 1e6;   // s; longer ones too (speeds would underflow)
/// The disk that classical grid plans (vertex and swap conflicts forbidden,
/// following allowed) keep free of overlaps at unit speed: two agents turning
/// a corner one cell apart come no closer than sqrt(1/2), twice this radius.
inline constexpr double kClassicalRadius = 0.35355339059327373;  // sqrt(2)/4 m
}  // namespace defaults

/// Which of a LoRR file's two action lists to import.
enum class LorrPaths { actual, planner };

/// What the command line tells an importer beyond the file itself; each
/// importer uses the fields its format needs and refuses (InputError) a
/// missing one it cannot do without.
struct ImportOptions {
  std::optional<std::filesystem::path> map;   // --map: the map the plan was made on
  std::optional<double> dt_s;                 // --dt: seconds per timestep (or action)
  LorrPaths lorr_paths = LorrPaths::actual;   // --lorr-paths
  std::optional<std::filesystem::path> scen;  // --scen: MovingAI scenario (MAPF Tracker)
  std::optional<int> scen_agents;             // --scen-agents: how many of its agents
  /// Told, one line each, what the file says that is doubtful but not wrong
  /// (a map of another name than the one the file names); may be empty.
  std::function<void(const std::string&)> warn;
  /// Messages name the options as Python's keywords (`map=FILE`) rather
  /// than as the command line's flags (`--map FILE`).
  bool keyword_names = false;
  double dt_or_default() const { return dt_s.value_or(defaults::kDt); }
};

/// InputError naming `where` unless dt is within [kMinDt, kMaxDt] seconds.
void check_timestep(double dt_s, const std::string& where);

struct Importer {
  std::string_view name;     // the --import value, e.g. "lacam"
  std::string_view summary;  // one line for --help
  /// True when `head` (the file's first bytes, up to 4 KiB) looks like this
  /// format; `--import auto` takes the first importer that recognises it.
  bool (*recognises)(std::string_view head);
  Plan (*read)(const std::filesystem::path& file, const ImportOptions& options);
};

/// Every importer, in the order `--import auto` tries them.
std::span<const Importer> importers();

/// The importer named `name`; InputError naming `flag` and the known names otherwise.
const Importer& find_importer(std::string_view name, const std::string& flag = "--import");

/// The first importer that recognises `file`'s content; InputError naming the
/// file when none does.
const Importer& detect_importer(const std::filesystem::path& file);

/// For a file given where a mapfkc plan was expected and not read as one:
/// what it looks like and where it goes ("a lacam solution: read it with
/// --import lacam"; "a MovingAI map: give it with --map"); nothing when it
/// looks like none of the files mapfkc knows.
std::optional<std::string> foreign_file_hint(const std::filesystem::path& file);

}  // namespace mapfkc::import
