#include "mapfkc/import/aasipp_import.hpp"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/format/text_lines.hpp"
#include "xml_sections.hpp"

namespace mapfkc::import {
namespace {

double positive(const xml::Document& document, const pugi::xml_node& agent, const char* name) {
  const double value = xml::required_number(document, agent, name);
  if (!(value > 0.0)) xml::fail(document, agent, std::string(name) + " must be positive");
  return value;
}

Point point_of(const xml::Document& document, const pugi::xml_node& node, const char* x,
               const char* y) {
  return {xml::required_number(document, node, x), xml::required_number(document, node, y)};
}

/// One agent of the older layout's task (the different_agent_sizes branch):
/// inside `<map>`, `<startx> <starty> <finishx> <finishy>` elements in
/// sequence per agent (x the column), a `<size>` applying to the agent whose
/// `<finishy>` has not come yet (its map.cpp), 0.5 when absent.
struct OldTask {
  Point start;
  Point goal;
  double size = 0.5;
};

double element_number(const xml::Document& document, const pugi::xml_node& node) {
  const std::string text(trim(node.child_value()));
  const std::optional<double> value = read_number(text);
  if (!value) xml::fail(document, node, "expected a finite number, found '" + text + "'");
  return *value;
}

std::vector<OldTask> read_old_task(const xml::Document& document, const pugi::xml_node& map) {
  std::vector<OldTask> tasks;
  OldTask current;
  for (pugi::xml_node node = map.first_child(); node; node = node.next_sibling()) {
    const std::string_view name = node.name();
    if (name == "startx") current.start.x = element_number(document, node);
    if (name == "starty") current.start.y = element_number(document, node);
    if (name == "finishx") current.goal.x = element_number(document, node);
    if (name == "size") {
      current.size = element_number(document, node);
      if (!(current.size > 0.0)) xml::fail(document, node, "size must be positive");
    }
    if (name == "finishy") {
      current.goal.y = element_number(document, node);
      tasks.push_back(current);
      current = OldTask{};
      if (tasks.size() > limits::kMaxAgents) {
        xml::fail(document, node,
                  "more agents than the limit of " + std::to_string(limits::kMaxAgents));
      }
    }
  }
  return tasks;
}

}  // namespace

Plan parse_aasipp_log(std::string_view text, const std::string& file,
                      const std::optional<MapRef>& map) {
  xml::Document document;
  xml::OpenedLog opened = xml::open_log(document, text, file, map, "aasipp", "an AA-SIPP-m log");
  const pugi::xml_node log = opened.log;
  Plan& plan = opened.plan;
  std::vector<xml::ImportedAgent> agents;
  // The different_agent_sizes branch: the task sits in <map>, the log's
  // agents carry only their number, and every agent moves at speed 1.
  const pugi::xml_node map_node = opened.root.child("map");
  if (!log.child("agent").attribute("start.x") && map_node.child("startx")) {
    const std::vector<OldTask> tasks = read_old_task(document, map_node);
    std::vector<bool> logged(tasks.size(), false);
    int index = 0;
    for (pugi::xml_node agent = log.child("agent"); agent; agent = agent.next_sibling("agent")) {
      const std::size_t slot = static_cast<std::size_t>(xml::agent_id(agent, index));
      if (slot >= tasks.size()) {
        xml::fail(document, agent,
                  "agent " + std::to_string(slot) + " is not in the task's " +
                      std::to_string(tasks.size()) + " agents");
      }
      logged[slot] = true;
      agents.push_back(xml::import_agent(
          document, agent, index, tasks[slot].start, tasks[slot].goal, std::nullopt, std::nullopt,
          Model{tasks[slot].size, 1.0, std::nullopt, std::nullopt, 0.0}));
      ++index;
    }
    for (std::size_t k = 0; k < tasks.size(); ++k) {
      if (logged[k]) continue;
      xml::ImportedAgent missing;
      missing.agent.id = static_cast<int>(k);
      missing.model = Model{tasks[k].size, 1.0, std::nullopt, std::nullopt, 0.0};
      missing.without_path = true;
      missing.agent.start = tasks[k].start;
      missing.agent.goal = tasks[k].goal;
      missing.agent.states = {State{0.0, tasks[k].start.x, tasks[k].start.y, 0.0, 0.0}};
      agents.push_back(std::move(missing));
    }
    if (agents.empty()) xml::fail(document, log, "the log has no <agent>");
    xml::assemble_plan(plan, std::move(agents), Model{0.5, 1.0, std::nullopt, std::nullopt, 0.0},
                       file);
    return std::move(plan);
  }
  int index = 0;
  for (pugi::xml_node agent = log.child("agent"); agent; agent = agent.next_sibling("agent")) {
    if (agents.size() >= limits::kMaxAgents) {
      xml::fail(document, agent,
                "more agents than the limit of " + std::to_string(limits::kMaxAgents));
    }
    const bool headings =
        agent.attribute("start.heading") ||
        xml::section_parent(agent.child("path")).child("section").attribute("start.heading");
    const Model model{positive(document, agent, "size"), positive(document, agent, "movespeed"),
                      std::nullopt, std::nullopt,
                      headings ? 0.5 / positive(document, agent, "rotationspeed") : 0.0};
    agents.push_back(
        xml::import_agent(document, agent, index, point_of(document, agent, "start.x", "start.y"),
                          point_of(document, agent, "goal.x", "goal.y"),
                          xml::heading_attribute(document, agent, "start.heading"),
                          xml::heading_attribute(document, agent, "goal.heading"), model));
    ++index;
  }
  if (agents.empty()) xml::fail(document, log, "the log has no <agent>");
  xml::assemble_plan(plan, std::move(agents), Model{0.5, 1.0, std::nullopt, std::nullopt, 0.0},
                     file);
  return std::move(plan);
}

Plan read_aasipp_log(const std::filesystem::path& path,
                     const std::optional<std::filesystem::path>& map_file) {
  return xml::read_log_file(path, map_file, parse_aasipp_log);
}

bool looks_like_aasipp_log(std::string_view head) {
  auto has = [head](std::string_view s) { return head.find(s) != std::string_view::npos; };
  return has("<root") &&
         (has("movespeed=") || has("pathfound=") || has("<taskfilename>") || has("<startx>"));
}

}  // namespace mapfkc::import
