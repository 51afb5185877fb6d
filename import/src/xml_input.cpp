#include "xml_input.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/format/text_lines.hpp"

namespace mapfkc::import::xml {

namespace {

/// Elements the importers and the map reader never read (search traces of a
/// high loglevel, anything else) that a document may hold: the DOM costs
/// about 64 bytes an element whatever its size in the file (`<a/>` is 4),
/// so memory is bounded by what is kept, not by the file.
constexpr std::size_t kMaxUnreadElements = 1000000;

bool is_read(std::string_view name) {
  static constexpr std::array<std::string_view, 22> kRead{"root",    "map",
                                                          "width",   "height",
                                                          "grid",    "row",
                                                          "agent",   "agents",
                                                          "log",     "path",
                                                          "hplevel", "section",
                                                          "summary", "mapfilename",
                                                          "startx",  "starty",
                                                          "finishx", "finishy",
                                                          "size",    "taskfilename",
                                                          "options", "defaultparameters"};
  return std::find(kRead.begin(), kRead.end(), name) != kRead.end();
}

/// Elements of any name a log within the limits can need: its sections, a
/// few per agent (agent, path, hplevel, summary and the task's), the rows.
constexpr std::size_t kMaxElements = limits::kMaxImportStates / 4 + 8 * limits::kMaxAgents +
                                     2 * limits::kMaxMapSide + kMaxUnreadElements;

/// Counts the start tags, and those whose names the readers do not use,
/// without parsing.
void check_unread_elements(std::string_view text, const std::string& file) {
  std::size_t unread = 0;
  std::size_t elements = 0;
  for (std::size_t at = text.find('<'); at != std::string_view::npos; at = text.find('<', at + 1)) {
    const std::size_t begin = at + 1;
    if (begin >= text.size()) break;
    const char c = text[begin];
    if (c == '/' || c == '?' || c == '!') continue;
    std::size_t end = begin;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end])) &&
           text[end] != '/' && text[end] != '>')
      ++end;
    if (++elements > kMaxElements) {
      throw InputError(file, "",
                       "more than " + std::to_string(kMaxElements) +
                           " elements, more than any log within the limits holds");
    }
    if (is_read(text.substr(begin, end - begin))) continue;
    if (++unread > kMaxUnreadElements) {
      throw InputError(file, "",
                       "more than " + std::to_string(kMaxUnreadElements) +
                           " elements that no importer reads (e.g. <" +
                           std::string(text.substr(begin, std::min<std::size_t>(end - begin, 40))) +
                           ">); write the log with a lower loglevel");
    }
  }
}

}  // namespace

void parse(Document& document, std::string_view text, const std::string& file) {
  check_unread_elements(text, file);
  document.file = file;
  document.text = std::string(text);
  const pugi::xml_parse_result result =
      document.doc.load_buffer(document.text.data(), document.text.size(),
                               pugi::parse_default | pugi::parse_ws_pcdata_single);
  if (!result) {
    throw InputError(file, line_column(document, result.offset),
                     std::string("malformed XML: ") + result.description());
  }
}

std::string line_column(const Document& document, std::ptrdiff_t offset) {
  return text_location_at(document.text,
                          static_cast<std::size_t>(std::max<std::ptrdiff_t>(offset, 0)));
}

std::string path_of(const pugi::xml_node& node) {
  std::vector<std::string> parts;
  for (pugi::xml_node n = node; n && n.type() == pugi::node_element; n = n.parent()) {
    int position = 1;
    for (pugi::xml_node s = n.previous_sibling(n.name()); s; s = s.previous_sibling(n.name())) {
      ++position;
    }
    const bool several = position > 1 || n.next_sibling(n.name());
    parts.push_back(std::string(n.name()) +
                    (several ? "[" + std::to_string(position) + "]" : std::string()));
  }
  std::string path;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) path += "/" + *it;
  return path.empty() ? "/" : path;
}

void fail(const Document& document, const pugi::xml_node& node, const std::string& message) {
  // pugixml gives an element's offset at its name: one past the '<'.
  const std::ptrdiff_t offset = node.offset_debug() - (node.type() == pugi::node_element ? 1 : 0);
  throw InputError(document.file, line_column(document, offset) + " (" + path_of(node) + ")",
                   message);
}

std::optional<double> number_attribute(const Document& document, const pugi::xml_node& node,
                                       const char* name) {
  const pugi::xml_attribute attribute = node.attribute(name);
  if (!attribute) return std::nullopt;
  const std::string text(trim(attribute.value()));
  const std::optional<double> value = read_number(text);
  if (!value) {
    fail(document, node,
         std::string("attribute ") + name + ": expected a finite number, found '" +
             attribute.value() + "'");
  }
  return *value;
}

double required_number(const Document& document, const pugi::xml_node& node, const char* name) {
  const std::optional<double> value = number_attribute(document, node, name);
  if (!value) fail(document, node, std::string("missing attribute ") + name);
  return *value;
}

int required_int(const Document& document, const pugi::xml_node& node, const char* name) {
  const double value = required_number(document, node, name);
  if (value != std::floor(value) || std::abs(value) > 1e9) {
    fail(document, node, std::string("attribute ") + name + ": expected an integer");
  }
  return static_cast<int>(value);
}

namespace {

std::optional<int> size_field(const Document& document, const pugi::xml_node& map,
                              const pugi::xml_node& grid, const char* name) {
  if (grid.attribute(name)) return required_int(document, grid, name);
  const pugi::xml_node child = map.child(name);
  if (!child) return std::nullopt;
  const std::string text(trim(child.child_value()));
  IntegerError error = IntegerError::none;
  const std::optional<long long> value = read_integer<long long>(text, &error);
  if (error == IntegerError::not_an_integer) {
    fail(document, child, std::string("expected an integer ") + name);
  }
  // Out of range either way: past the limit, refused with the map's size.
  const long long bounded = value.value_or(text.front() == '-' ? -1 : limits::kMaxMapSide + 1LL);
  return static_cast<int>(std::clamp<long long>(bounded, -1, limits::kMaxMapSide + 1LL));
}

}  // namespace

Grid read_grid(const Document& document, const pugi::xml_node& map) {
  const pugi::xml_node grid = map.child("grid");
  if (!grid) fail(document, map, "no <grid> element in <map>");
  std::vector<std::string> rows;
  for (pugi::xml_node row = grid.child("row"); row; row = row.next_sibling("row")) {
    std::string cells;
    for (std::string_view word : split_words(row.child_value())) {
      if (word == "0") {
        cells += '.';
      } else if (word == "1") {
        cells += '@';
      } else {
        fail(document, row,
             "a <row> holds 0 (free) and 1 (blocked), found '" + std::string(word) + "'");
      }
      if (cells.size() > static_cast<std::size_t>(limits::kMaxMapSide)) {
        fail(document, row, "the row is wider than the limit");
      }
    }
    rows.push_back(std::move(cells));
    if (rows.size() > static_cast<std::size_t>(limits::kMaxMapSide)) {
      fail(document, grid, "the grid is taller than the limit");
    }
  }
  if (rows.empty()) fail(document, grid, "the grid has no <row>");
  const int height =
      size_field(document, map, grid, "height").value_or(static_cast<int>(rows.size()));
  const int width =
      size_field(document, map, grid, "width").value_or(static_cast<int>(rows[0].size()));
  if (width <= 0 || height <= 0 || width > limits::kMaxMapSide || height > limits::kMaxMapSide ||
      static_cast<long long>(width) * height > limits::kMaxMapCells) {
    fail(document, grid,
         "the grid's size " + std::to_string(width) + "x" + std::to_string(height) +
             " is not positive or larger than the limit");
  }
  if (rows.size() != static_cast<std::size_t>(height)) {
    fail(document, grid,
         "the grid has " + std::to_string(rows.size()) + " rows, its height is " +
             std::to_string(height));
  }
  pugi::xml_node row = grid.child("row");
  for (const std::string& cells : rows) {
    if (cells.size() != static_cast<std::size_t>(width)) {
      fail(document, row,
           "the row has " + std::to_string(cells.size()) + " cells, the width is " +
               std::to_string(width));
    }
    row = row.next_sibling("row");
  }
  return Grid(std::move(rows));
}

}  // namespace mapfkc::import::xml
