#include "xml_sections.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/import/map_file.hpp"

namespace mapfkc::import::xml {
namespace {

constexpr double kJoinTolerance = 1e-6;  // m: a section starts where the one before ended

struct Ends {
  Point from;
  Point to;
};

Ends read_ends(const Document& document, const pugi::xml_node& section) {
  if (section.attribute("start_i")) {
    return {{required_number(document, section, "start_j"),
             required_number(document, section, "start_i")},
            {required_number(document, section, "goal_j"),
             required_number(document, section, "goal_i")}};
  }
  if (!section.attribute("start.x")) {
    fail(document, section,
         "a section needs start_i/start_j/goal_i/goal_j or start.x/start.y/"
         "goal.x/goal.y");
  }
  // finish.x/finish.y: the CCBS_Focal and CCBS-graphs branches and
  // AA-SIPP-m's different_agent_sizes branch (their CNS_TAG_ATTR_FX).
  const bool finish = !section.attribute("goal.x") && section.attribute("finish.x");
  return {{required_number(document, section, "start.x"),
           required_number(document, section, "start.y")},
          {required_number(document, section, finish ? "finish.x" : "goal.x"),
           required_number(document, section, finish ? "finish.y" : "goal.y")}};
}

/// A bound on a state coordinate or time: what mapfkc writes, it reads back.
void check_magnitude(const Document& document, const pugi::xml_node& section, double value,
                     const char* what) {
  if (std::abs(value) > limits::kMaxStateMagnitude) {
    fail(document, section,
         std::string(what) + " beyond a plan's limit of 1e9: " + std::to_string(value));
  }
}

}  // namespace

std::optional<double> heading_attribute(const Document& document, const pugi::xml_node& node,
                                        const char* name) {
  const pugi::xml_attribute attribute = node.attribute(name);
  if (!attribute || std::strcmp(attribute.value(), "whatever") == 0) return std::nullopt;
  return heading_from_y_up(required_number(document, node, name));
}

pugi::xml_node section_parent(const pugi::xml_node& path) {
  // CCBS-kc, CCBS_Focal, CCBS-graphs and AA-SIPP-m's different_agent_sizes
  // put the sections under <path><hplevel>.
  if (!path.child("section") && path.child("hplevel")) return path.child("hplevel");
  return path;
}

SectionList read_sections(const Document& document, const pugi::xml_node& path) {
  SectionList list;
  double total_s = 0.0;
  for (pugi::xml_node section = section_parent(path).child("section"); section;
       section = section.next_sibling("section")) {
    const Ends ends = read_ends(document, section);
    // `length` is the older writers' name for the section's duration (their
    // `iter->g - it->g`, time including waits and turns).
    const char* duration_name =
        !section.attribute("duration") && section.attribute("length") ? "length" : "duration";
    const double duration = required_number(document, section, duration_name);
    if (duration < 0.0) fail(document, section, "the duration must not be negative");
    for (const double value : {ends.from.x, ends.from.y, ends.to.x, ends.to.y})
      check_magnitude(document, section, value, "a coordinate");
    total_s += duration;
    check_magnitude(document, section, total_s, "the path's time");
    const double distance = std::hypot(ends.to.x - ends.from.x, ends.to.y - ends.from.y);
    const bool moves = distance > 1e-9;
    if (moves && duration <= 0.0) fail(document, section, "a move needs a positive duration");
    if (moves && !(distance / duration <= limits::kMaxStateMagnitude)) {
      fail(document, section,
           "the move is faster than a plan can hold (" + message_number(distance) + " m in " +
               message_number(duration) + " s)");
    }
    if (!list.sections.empty()) {
      const Point end = list.sections.back().to;
      if (std::hypot(end.x - ends.from.x, end.y - ends.from.y) > kJoinTolerance) {
        fail(document, section, "the section does not start where the one before ended");
      }
    } else {
      list.start_heading = heading_attribute(document, section, "start.heading");
    }
    list.goal_heading = heading_attribute(document, section, "goal.heading");
    list.sections.push_back({ends.from, ends.to, duration});
    if (list.sections.size() > limits::kMaxImportStates / 4) {
      fail(document, section, "the path has too many sections");
    }
  }
  return list;
}

int agent_id(const pugi::xml_node& agent, int index) {
  for (const char* name : {"number", "id"}) {
    const std::string_view text = agent.attribute(name).value();
    const std::optional<int> value = read_integer<int>(text);
    if (value && *value >= 0) return *value;
  }
  return index;
}

}  // namespace mapfkc::import::xml

namespace mapfkc::import::xml {

ImportedAgent import_agent(const Document& document, const pugi::xml_node& agent_node, int index,
                           std::optional<Point> start, std::optional<Point> goal,
                           std::optional<double> start_heading, std::optional<double> goal_heading,
                           const Model& model) {
  ImportedAgent imported;
  imported.model = model;
  PlanAgent& agent = imported.agent;
  agent.id = agent_id(agent_node, index);
  const pugi::xml_node path = agent_node.child("path");
  const bool found =
      path && std::strcmp(path.attribute("pathfound").as_string("true"), "false") != 0;
  SectionList list;
  if (found) list = read_sections(document, path);
  if (!list.sections.empty()) {
    const Section& first = list.sections.front();
    if (start && std::hypot(start->x - first.from.x, start->y - first.from.y) > 1e-6) {
      fail(document, path, "the path does not begin at the agent's start");
    }
    agent.start = start;
    agent.goal = goal.value_or(list.sections.back().to);
    agent.states = section_states(list.sections, start_heading ? start_heading : list.start_heading,
                                  goal_heading ? goal_heading : list.goal_heading);
    return imported;
  }
  // No section: an agent already at its goal, or one the planner found no path for.
  imported.without_path = !found || !start || !goal || !(*start == *goal);
  if (!start) {
    imported.placed = false;
    return imported;
  }
  agent.start = start;
  agent.goal = goal.value_or(*start);
  agent.states = {State{0.0, start->x, start->y, start_heading.value_or(0.0), 0.0}};
  return imported;
}

void assemble_plan(Plan& plan, std::vector<ImportedAgent> agents, const Model& fallback,
                   const std::string& file) {
  if (agents.size() > limits::kMaxAgents) {
    throw InputError(file, "",
                     "the log has " + std::to_string(agents.size()) +
                         " agents, more than the limit of " + std::to_string(limits::kMaxAgents));
  }
  std::sort(agents.begin(), agents.end(),
            [](const ImportedAgent& a, const ImportedAgent& b) { return a.agent.id < b.agent.id; });
  plan.model = fallback;
  for (const ImportedAgent& a : agents) {
    if (a.placed) {
      plan.model = a.model;
      break;
    }
  }
  Json without_path = Json::array();
  for (std::size_t k = 0; k < agents.size(); ++k) {
    if (k > 0 && agents[k].agent.id == agents[k - 1].agent.id) {
      throw InputError(file, "", "agent " + std::to_string(agents[k].agent.id) + " appears twice");
    }
    if (agents[k].without_path) without_path.push_back(agents[k].agent.id);
    if (!agents[k].placed) continue;
    if (!(agents[k].model == plan.model)) agents[k].agent.model = agents[k].model;
    plan.agents.push_back(std::move(agents[k].agent));
  }
  if (!without_path.empty()) plan.planner["without_path"] = without_path;
}

OpenedLog open_log(Document& document, std::string_view text, const std::string& file,
                   const std::optional<MapRef>& map, std::string_view importer,
                   std::string_view what) {
  parse(document, text, file);
  OpenedLog opened;
  opened.root = document.doc.child("root");
  if (!opened.root) throw InputError(file, "", std::string(what) + " has a <root> element");
  opened.log = opened.root.child("log");
  if (!opened.log) fail(document, opened.root, "no <log> element: the file is a task, not a log");
  if (map) {
    opened.plan.map = *map;
  } else if (const pugi::xml_node map_node = opened.root.child("map")) {
    opened.plan.map.grid = read_grid(document, map_node);
  } else {
    throw InputError(file, "", "the log holds no <map>: give the map with --map FILE");
  }
  opened.plan.planner =
      Json{{"imported", importer}, {"file", std::filesystem::path(file).filename().string()}};
  return opened;
}

Plan read_log_file(const std::filesystem::path& path,
                   const std::optional<std::filesystem::path>& map_file, LogParser parse) {
  std::optional<MapRef> map;
  if (map_file) map = read_map_file(*map_file);
  return parse(read_text_file(path), path.string(), map);
}

}  // namespace mapfkc::import::xml
