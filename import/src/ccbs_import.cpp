#include "mapfkc/import/ccbs_import.hpp"

#include <vector>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/limits.hpp"
#include "xml_sections.hpp"

namespace mapfkc::import {
namespace {

/// CCBS-kc's CN_DEFAULT_SIZE: the radius of its agents without a `size`.
constexpr double kCcbsKcRadius = 0.49999;

struct Task {
  std::optional<Point> start;
  std::optional<Point> goal;
  pugi::xml_node node;  // the task's <agent>, for its size and speeds
};

/// The task's agents: `<root><agent start_i start_j goal_i goal_j/>` (master,
/// CCBS_Focal, CCBS-graphs, AA-CCBS) or CCBS-kc's `<root><agents><agent
/// start.x start.y goal.x goal.y [size movespeed rotationspeed]/>`.
std::vector<Task> read_task(const xml::Document& document, const pugi::xml_node& root) {
  std::vector<Task> tasks;
  const pugi::xml_node holder = root.child("agent") ? root : root.child("agents");
  for (pugi::xml_node agent = holder.child("agent"); agent; agent = agent.next_sibling("agent")) {
    Task task;
    task.node = agent;
    if (agent.attribute("start_id") && !agent.attribute("start_i")) {
      xml::fail(document, agent, "a roadmap (graphml) task: only grid instances are supported");
    }
    if (agent.attribute("start_i")) {
      task.start = Point{xml::required_number(document, agent, "start_j"),
                         xml::required_number(document, agent, "start_i")};
      task.goal = Point{xml::required_number(document, agent, "goal_j"),
                        xml::required_number(document, agent, "goal_i")};
    } else if (agent.attribute("start.x")) {
      task.start = Point{xml::required_number(document, agent, "start.x"),
                         xml::required_number(document, agent, "start.y")};
      task.goal = Point{xml::required_number(document, agent, "goal.x"),
                        xml::required_number(document, agent, "goal.y")};
    }
    tasks.push_back(task);
    if (tasks.size() > limits::kMaxAgents) {
      xml::fail(document, agent,
                "more task agents than the limit of " + std::to_string(limits::kMaxAgents));
    }
  }
  return tasks;
}

/// `size`, `movespeed`, `rotationspeed` of the first of `nodes` that has it
/// (the log's agent, the task's agent, CCBS-kc's <defaultparameters>).
Model agent_model(const xml::Document& document, std::initializer_list<pugi::xml_node> nodes,
                  double radius, bool headings) {
  Model model{radius, 1.0, std::nullopt, std::nullopt, 0.0};
  auto positive = [&](const char* name) -> std::optional<double> {
    for (const pugi::xml_node& node : nodes) {
      if (!node) continue;
      const std::optional<double> value = xml::number_attribute(document, node, name);
      if (!value) continue;
      if (!(*value > 0.0)) xml::fail(document, node, std::string(name) + " must be positive");
      return value;
    }
    return std::nullopt;
  };
  if (const auto size = positive("size")) model.radius_m = *size;
  if (const auto speed = positive("movespeed")) model.v_max = *speed;
  if (const auto rotation = positive("rotationspeed"); rotation && headings) {
    model.turn_time_s = 0.5 / *rotation;
  }
  return model;
}

std::optional<Point> point_attributes(const xml::Document& document, const pugi::xml_node& node,
                                      const char* x, const char* y) {
  if (!node.attribute(x)) return std::nullopt;
  return Point{xml::required_number(document, node, x), xml::required_number(document, node, y)};
}

}  // namespace

Plan parse_ccbs_log(std::string_view text, const std::string& file,
                    const std::optional<MapRef>& map) {
  xml::Document document;
  xml::OpenedLog opened = xml::open_log(document, text, file, map, "ccbs", "a Continuous-CBS log");
  const pugi::xml_node root = opened.root;
  const pugi::xml_node log = opened.log;
  Plan& plan = opened.plan;
  const std::vector<Task> tasks = read_task(document, root);
  const pugi::xml_node defaults = root.child("agents").child("defaultparameters");
  const double radius = root.child("agents") ? kCcbsKcRadius : kCcbsRadius;
  std::vector<xml::ImportedAgent> agents;
  std::vector<bool> logged(tasks.size(), false);
  int index = 0;
  for (pugi::xml_node agent = log.child("agent"); agent; agent = agent.next_sibling("agent")) {
    if (agents.size() >= limits::kMaxAgents) {
      xml::fail(document, agent,
                "more agents than the limit of " + std::to_string(limits::kMaxAgents));
    }
    // The log's agent `number` is its task's position (AA-CCBS logs its
    // agents by id, not in order).
    const int id = xml::agent_id(agent, index);
    const std::size_t slot = static_cast<std::size_t>(id);
    const Task task = slot < tasks.size() ? tasks[slot] : Task{};
    if (slot < tasks.size()) logged[slot] = true;
    const std::optional<Point> start = point_attributes(document, agent, "start.x", "start.y")
                                           .value_or(task.start.value_or(Point{}));
    const bool known = agent.attribute("start.x") || task.start;
    const std::optional<Point> goal = agent.attribute("goal.x")
                                          ? point_attributes(document, agent, "goal.x", "goal.y")
                                          : task.goal;
    const pugi::xml_node first = xml::section_parent(agent.child("path")).child("section");
    const bool headings = first.attribute("start.heading") || agent.attribute("start.heading");
    auto heading = [&](const char* name) {
      for (const pugi::xml_node& node : {agent, task.node, defaults}) {
        if (node && node.attribute(name)) return xml::heading_attribute(document, node, name);
      }
      return std::optional<double>{};
    };
    agents.push_back(
        xml::import_agent(document, agent, index, known ? start : std::nullopt, goal,
                          heading("start.heading"), heading("goal.heading"),
                          agent_model(document, {agent, task.node, defaults}, radius, headings)));
    ++index;
  }
  // Every agent of the task is imported: one the log leaves out has no path
  // (formats.md: listed in without_path, its goal reported unreached).
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    if (logged[k]) continue;
    xml::ImportedAgent missing;
    missing.agent.id = static_cast<int>(k);
    missing.model = agent_model(document, {tasks[k].node, defaults}, radius, false);
    missing.without_path = true;
    if (tasks[k].start) {
      missing.agent.start = tasks[k].start;
      missing.agent.goal = tasks[k].goal.value_or(*tasks[k].start);
      missing.agent.states = {State{0.0, tasks[k].start->x, tasks[k].start->y, 0.0, 0.0}};
    } else {
      missing.placed = false;
    }
    agents.push_back(std::move(missing));
  }
  if (agents.empty()) xml::fail(document, log, "the log has no <agent> and the task none either");
  xml::assemble_plan(plan, std::move(agents), Model{radius, 1.0, std::nullopt, std::nullopt, 0.0},
                     file);
  return std::move(plan);
}

Plan read_ccbs_log(const std::filesystem::path& path,
                   const std::optional<std::filesystem::path>& map_file) {
  return xml::read_log_file(path, map_file, parse_ccbs_log);
}

bool looks_like_ccbs_log(std::string_view head) {
  auto has = [head](std::string_view s) { return head.find(s) != std::string_view::npos; };
  // AA-SIPP-m's marks: pathfound (every version), <taskfilename> (master)
  // and the task inside <map> (<startx>, different_agent_sizes). A CCBS
  // kinematic log has movespeed and size too, but none of these.
  if (has("pathfound=") || has("<taskfilename>") || has("<startx>")) return false;
  return has("<root") && (has("start_i=") || has("<section") || has("<hplevel") ||
                          has("<defaultparameters") || has("start.x="));
}

}  // namespace mapfkc::import
