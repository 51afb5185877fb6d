// The `<path><section …/>…</path>` of Continuous-CBS and AA-SIPP-m logs, read
// into sections: `start_i/start_j/goal_i/goal_j` (i the row, j the column) or
// `start.x/start.y/goal.x/goal.y` (x the column, y the row) with optional
// `start.heading/goal.heading` (counter-clockwise from +x, y up), and
// `duration`. Private to import/.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mapfkc/import/section_path.hpp"
#include "xml_input.hpp"

namespace mapfkc::import::xml {

struct SectionList {
  std::vector<Section> sections;
  std::optional<double> start_heading;  // mapfkc convention, from the first section
  std::optional<double> goal_heading;   // from the last section
};

/// The sections of a `<path>`; InputError (line, column and element path) on
/// missing or malformed attributes, a negative duration, a move of zero
/// duration or a section that does not start where the one before ended.
SectionList read_sections(const Document& document, const pugi::xml_node& path);

/// The element holding a `<path>`'s sections: the path itself or, in the
/// older writers' layout, its `<hplevel>`.
pugi::xml_node section_parent(const pugi::xml_node& path);

/// A heading attribute converted to mapfkc's convention; nullopt when absent
/// or "whatever" (AA-SIPP-m's free goal heading).
std::optional<double> heading_attribute(const Document& document, const pugi::xml_node& node,
                                        const char* name);

/// The plan's id of an agent element: its `number` or `id` attribute when it
/// is a non-negative integer, else `index`.
int agent_id(const pugi::xml_node& agent, int index);

/// One imported agent before it joins the plan.
/// Parses a planner's XML log and starts its plan: `<root>` and `<log>` must
/// be there (a task file has no log), the map is `map` when given, else the
/// log's own `<map>`; `planner` records the importer and the file's name.
/// `what` names the format in messages ("an AA-SIPP-m log").
struct OpenedLog {
  pugi::xml_node root;
  pugi::xml_node log;
  Plan plan;
};
OpenedLog open_log(Document& document, std::string_view text, const std::string& file,
                   const std::optional<MapRef>& map, std::string_view importer,
                   std::string_view what);

/// A log reader's parse function: the text, the file it came from, the map.
using LogParser = Plan (*)(std::string_view text, const std::string& file,
                           const std::optional<MapRef>& map);

/// Reads the log at `path` with `parse`, on the map in `map_file` when given
/// (read first, so a bad map is refused before the log is read).
Plan read_log_file(const std::filesystem::path& path,
                   const std::optional<std::filesystem::path>& map_file, LogParser parse);

struct ImportedAgent {
  PlanAgent agent;
  Model model;
  bool without_path = false;  // listed in planner.without_path
  bool placed = true;         // false: start unknown, left out of the plan
};

/// Fills `plan.agents` and `plan.model` (the first agent's model; an agent
/// whose model differs carries its own), sorts by id, refuses duplicate ids
/// and more agents than limits::kMaxAgents, and lists the agents without a
/// path in `planner.without_path`.
void assemble_plan(Plan& plan, std::vector<ImportedAgent> agents, const Model& fallback,
                   const std::string& file);

/// The agent's states from its `<path>` sections, or, for an agent without a
/// path, one state at `start` (when known).
ImportedAgent import_agent(const Document& document, const pugi::xml_node& agent_node, int index,
                           std::optional<Point> start, std::optional<Point> goal,
                           std::optional<double> start_heading, std::optional<double> goal_heading,
                           const Model& model);

}  // namespace mapfkc::import::xml
