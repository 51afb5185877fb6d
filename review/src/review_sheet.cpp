#include <string>

#include "html_text.hpp"
#include "review_sections.hpp"

namespace mapfkc::review {
namespace {

std::string percent(int part, int whole) {
  return html::fixed(whole > 0 ? 100.0 * part / whole : 0.0, 4) + "%";
}

std::string tile_link(const SheetTile& tile, const SheetInfo& sheet, const Report& report) {
  std::string agents;
  for (std::size_t i = 0; i < tile.agents.size(); ++i)
    agents += (i ? ", " : "") + std::to_string(tile.agents[i]);
  const std::string label = std::string(name_of(tile.type)) +
                            (tile.agents.size() == 1 ? ", agent " : ", agents ") + agents + " at " +
                            html::fixed(tile.t, 2) + " s";
  const std::string index = std::to_string(tile.violation);
  // A tile whose index is not a row of this report gets no link.
  if (tile.violation >= report.violations.size()) return {};
  // Its time and agents too: a violation past the table's cap per type has
  // no row, and the script then shows it in the replay alone.
  std::string agent_list;
  for (std::size_t i = 0; i < tile.agents.size(); ++i)
    agent_list += (i ? " " : "") + std::to_string(tile.agents[i]);
  return "<a class=\"tile\" href=\"#v" + index + "\" data-violation=\"" + index + "\" data-t=\"" +
         html::exact(tile.t) + "\" data-agents=\"" + agent_list +
         "\" style=\"left:" + percent(tile.left, sheet.width) +
         ";top:" + percent(tile.top, sheet.height) + ";width:" + percent(tile.width, sheet.width) +
         ";height:" + percent(tile.height, sheet.height) + "\" title=\"" + label +
         "\" aria-label=\"" + label + "\"></a>\n";
}

}  // namespace

std::string sheet_section(const Report& report, const ReviewPageAssets& assets) {
  if (assets.sheet.empty()) return {};
  const SheetInfo& sheet = assets.sheet_info;
  std::string out =
      "<section id=\"sheet-section\">\n<h2>Violation sheet</h2>\n<div class=\"sheet\">\n<img "
      "src=\"" +
      html::escape(assets.sheet) + "\" width=\"" + std::to_string(sheet.width) + "\" height=\"" +
      std::to_string(sheet.height) +
      "\" alt=\"A thumbnail of each violation episode, most severe first\">\n";
  for (const SheetTile& tile : sheet.tiles) out += tile_link(tile, sheet, report);
  out += "</div>\n<p class=\"note\">";
  if (!sheet.tiles.empty()) out += "A click on a thumbnail shows its row and the video there. ";
  if (sheet.more > 0) out += std::to_string(sheet.more) + " more episodes are in the table only.";
  return out + "</p>\n</section>\n";
}

}  // namespace mapfkc::review
