#include "mapfkc/import/ccbs_import.hpp"

#include <vector>

#include "mapfkc/format/file_io.hpp"
#include "mapfkc/format/input_error.hpp"
#include "mapfkc/import/map_file.hpp"
#include "xml_sections.hpp"

namespace mapfkc {
namespace {

struct Task {
  std::optional<Point> start;
  std::optional<Point> goal;
};

std::vector<Task> read_task(const xml::Document& document, const pugi::xml_node& root) {
  std::vector<Task> tasks;
  for (pugi::xml_node agent = root.child("agent"); agent; agent = agent.next_sibling("agent")) {
    Task task;
    if (agent.attribute("start_id") && !agent.attribute("start_i")) {
      xml::fail(document, agent, "a roadmap (graphml) task: only grid instances are supported");
    }
    if (agent.attribute("start_i")) {
      task.start = Point{xml::required_number(document, agent, "start_j"),
                         xml::required_number(document, agent, "start_i")};
      task.goal = Point{xml::required_number(document, agent, "goal_j"),
                        xml::required_number(document, agent, "goal_i")};
    }
    tasks.push_back(task);
  }
  return tasks;
}

Model agent_model(const xml::Document& document, const pugi::xml_node& agent, bool headings) {
  Model model{kCcbsRadius, 1.0, std::nullopt, std::nullopt, 0.0};
  auto positive = [&](const char* name) {
    const std::optional<double> value = xml::number_attribute(document, agent, name);
    if (value && !(*value > 0.0))
      xml::fail(document, agent, std::string(name) + " must be positive");
    return value;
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
  std::vector<xml::ImportedAgent> agents;
  int index = 0;
  for (pugi::xml_node agent = log.child("agent"); agent; agent = agent.next_sibling("agent")) {
    const Task task =
        index < static_cast<int>(tasks.size()) ? tasks[static_cast<std::size_t>(index)] : Task{};
    const std::optional<Point> start = point_attributes(document, agent, "start.x", "start.y")
                                           .value_or(task.start.value_or(Point{}));
    const bool known = agent.attribute("start.x") || task.start;
    const std::optional<Point> goal = agent.attribute("goal.x")
                                          ? point_attributes(document, agent, "goal.x", "goal.y")
                                          : task.goal;
    const bool headings = agent.child("path").child("section").attribute("start.heading") ||
                          agent.attribute("start.heading");
    agents.push_back(xml::import_agent(document, agent, index, known ? start : std::nullopt, goal,
                                       xml::heading_attribute(document, agent, "start.heading"),
                                       xml::heading_attribute(document, agent, "goal.heading"),
                                       agent_model(document, agent, headings)));
    ++index;
  }
  xml::assemble_plan(plan, std::move(agents),
                     Model{kCcbsRadius, 1.0, std::nullopt, std::nullopt, 0.0}, file);
  return std::move(plan);
}

Plan read_ccbs_log(const std::filesystem::path& path,
                   const std::optional<std::filesystem::path>& map_file) {
  std::optional<MapRef> map;
  if (map_file) map = read_map_file(*map_file);
  return parse_ccbs_log(read_text_file(path), path.string(), map);
}

bool looks_like_ccbs_log(std::string_view head) {
  auto has = [head](std::string_view s) { return head.find(s) != std::string_view::npos; };
  return has("<root") && (has("start_i=") || has("<section")) && !has("movespeed=") &&
         !has("pathfound=") && !has("<taskfilename>");
}

}  // namespace mapfkc
