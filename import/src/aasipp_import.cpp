#include "mapfkc/import/aasipp_import.hpp"

#include <vector>

#include "mapfkc/format/file_io.hpp"
#include "mapfkc/format/input_error.hpp"
#include "mapfkc/import/map_file.hpp"
#include "xml_sections.hpp"

namespace mapfkc {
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

}  // namespace

Plan parse_aasipp_log(std::string_view text, const std::string& file,
                      const std::optional<MapRef>& map) {
  xml::Document document;
  xml::OpenedLog opened = xml::open_log(document, text, file, map, "aasipp", "an AA-SIPP-m log");
  const pugi::xml_node log = opened.log;
  Plan& plan = opened.plan;
  std::vector<xml::ImportedAgent> agents;
  int index = 0;
  for (pugi::xml_node agent = log.child("agent"); agent; agent = agent.next_sibling("agent")) {
    const bool headings = agent.attribute("start.heading") ||
                          agent.child("path").child("section").attribute("start.heading");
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
  std::optional<MapRef> map;
  if (map_file) map = read_map_file(*map_file);
  return parse_aasipp_log(read_text_file(path), path.string(), map);
}

bool looks_like_aasipp_log(std::string_view head) {
  auto has = [head](std::string_view s) { return head.find(s) != std::string_view::npos; };
  return has("<root") && (has("movespeed=") || has("pathfound=") || has("<taskfilename>"));
}

}  // namespace mapfkc
