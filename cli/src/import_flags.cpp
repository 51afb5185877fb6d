#include "import_flags.hpp"

#include <iostream>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/import/importer.hpp"

namespace mapfkc::cli {
namespace {

std::vector<std::string> import_choices() {
  std::vector<std::string> names;
  for (const import::Importer& importer : import::importers()) names.emplace_back(importer.name);
  names.emplace_back("auto");
  return names;
}

void refuse_unless(bool applies, const char* flag, const std::string& needs) {
  if (!applies) throw InputError(flag, "", "only for " + needs);
}

import::ImportOptions options_from(const ImportFlags& f, std::string_view kind){
    refuse_unless(f.lorr_paths.empty() || kind == "lorr", "--lorr-paths", "--import lorr");
refuse_unless(f.scen.empty() || kind == "tracker", "--scen", "--import tracker");
refuse_unless(!f.scen_agents || kind == "tracker", "--scen-agents", "--import tracker");
// The XML logs time every section themselves: a --dt would be ignored.
refuse_unless(!f.dt || (kind != "ccbs" && kind != "aasipp"), "--dt",
              "the grid formats (lacam, lorr, tracker, libmrp, eecbs); a " + std::string(kind) +
                  " log gives every section its duration");
import::ImportOptions o;
if (!f.map.empty()) o.map = f.map;
if (f.dt) {
  import::check_timestep(*f.dt, "--dt");
  o.dt_s = f.dt;
}
if (f.lorr_paths == "planner") o.lorr_paths = import::LorrPaths::planner;
if (!f.scen.empty()) o.scen = f.scen;
o.scen_agents = f.scen_agents;
return o;
}  // namespace

}  // namespace mapfkc::cli

void ImportFlags::add_to(CLI::App& cmd, bool required) {
  CLI::Option* kind_option =
      cmd.add_option("--import", kind,
                     "Read a foreign plan of this format (auto: recognise it and say which);\n"
                     "the formats are listed below")
          ->check(CLI::IsMember(import_choices()))
          ->group("Import");
  if (required) kind_option->required();
  cmd.add_option("--map", map, "The .map file an imported plan was made on")->group("Import");
  add_number_option(cmd, "--dt", dt,
                    "Seconds per timestep (per action for LoRR) of an imported grid plan (default\n"
                    "1; between 1e-6 and 1e6); ccbs and aasipp logs time their own sections")
      ->check(positive_number())
      ->group("Import");
  cmd.add_option("--lorr-paths", lorr_paths,
                 "LoRR: actual (default, what the simulator executed) or planner (what the\n"
                 "planner asked for)")
      ->check(CLI::IsMember({"actual", "planner"}))
      ->group("Import");
  cmd.add_option("--scen", scen, "MAPF Tracker: the MovingAI .scen with the starts and goals")
      ->group("Import");
  add_number_option(cmd, "--scen-agents", scen_agents,
                    "MAPF Tracker: the number of agents (the first N of --scen); picks the row of\n"
                    "a results CSV and must match the plan (default: as many as the plan has)")
      ->check(positive_whole_number())
      ->group("Import");
}

Plan ImportFlags::load(const std::string& input) const {
  if (!importing()) {
    const char* stray = !map.empty()          ? "--map"
                        : dt                  ? "--dt"
                        : !lorr_paths.empty() ? "--lorr-paths"
                        : !scen.empty()       ? "--scen"
                        : scen_agents         ? "--scen-agents"
                                              : nullptr;
    if (stray) throw InputError(stray, "", "only for an imported plan (with --import KIND)");
    try {
      return read_plan(input);
    } catch (const InputError&) {
      // "not valid JSON: 'a'" does not say what to do with a lacam solution.
      if (const std::optional<std::string> hint = import::foreign_file_hint(input))
        throw InputError(input, "", *hint);
      throw;
    }
  }
  const import::Importer& importer =
      kind == "auto" ? import::detect_importer(input) : import::find_importer(kind);
  if (kind == "auto") {
    // Escaped as in error messages: a file name can hold terminal escapes.
    std::cerr << "mapfkc: --import auto: reading " << printable(input, 1024) << " as "
              << importer.name << "\n";
  }
  import::ImportOptions options = options_from(*this, importer.name);
  options.warn = [](const std::string& warning) {
    std::cerr << "mapfkc: warning: " << warning << "\n";
  };
  return importer.read(input, options);
}

std::string import_formats_help() {
  std::string text = "\nFormats for --import:\n";
  for (const import::Importer& importer : import::importers()) {
    text += "  " + std::string(importer.name) + ": ";
    for (char c : importer.summary) text += c == '\n' ? std::string("\n    ") : std::string(1, c);
    text += "\n";
  }
  text +=
      "Each imported plan carries the model its source assumed (see docs/formats.md);\n"
      "model flags override it for a real robot.\n";
  return text;
}

std::vector<std::string> apply_model_flags(const ModelFlags& flags, Plan& plan) {
  plan.model = flags.apply(plan.model);
  for (PlanAgent& agent : plan.agents) {
    if (agent.model) agent.model = flags.apply(*agent.model);
  }
  return flags.names();
}

}  // namespace mapfkc::cli
