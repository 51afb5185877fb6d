// Reading the XML logs and maps of the Moscow PathPlanning group's planners
// (Continuous-CBS, AA-SIPP-m) with pugixml: parse errors turned into
// "line L, column C", attribute errors naming the element's path.
// Private to import/: no public header exposes pugixml.
#pragma once

#include <optional>
#include <pugixml.hpp>
#include <string>
#include <string_view>

#include "mapfkc/format/grid.hpp"

namespace mapfkc::import::xml {

/// A parsed document and the text it came from (for line/column of errors).
struct Document {
  std::string file;
  std::string text;
  pugi::xml_document doc;
};

/// Parses `text`; InputError naming `file` and "line L, column C" on malformed XML.
void parse(Document& document, std::string_view text, const std::string& file);

/// "line L, column C" of a byte offset into the document's text.
std::string line_column(const Document& document, std::ptrdiff_t offset);

/// The element's path for messages, e.g. "/root/log/agent[2]/path/section[3]"
/// (1-based positions among same-named siblings).
std::string path_of(const pugi::xml_node& node);

/// InputError at the element (its path, and its line and column).
[[noreturn]] void fail(const Document& document, const pugi::xml_node& node,
                       const std::string& message);

/// A finite number in attribute `name`; nullopt when absent, InputError when malformed.
std::optional<double> number_attribute(const Document& document, const pugi::xml_node& node,
                                       const char* name);
/// As number_attribute, but the attribute is required.
double required_number(const Document& document, const pugi::xml_node& node, const char* name);
/// A required integer attribute.
int required_int(const Document& document, const pugi::xml_node& node, const char* name);

/// The grid of a `<map>` element: `<grid [width= height=]><row>0 1 0 …</row>…`
/// (1 = blocked, 0 = free), the size from the grid's attributes or the map's
/// `<width>`/`<height>` children (Continuous-CBS) or, failing both, the rows.
/// Blocked cells become '@', free ones '.'.
Grid read_grid(const Document& document, const pugi::xml_node& map);

}  // namespace mapfkc::import::xml
