#include "mapfkc/import/map_file.hpp"

#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/text_lines.hpp"
#include "mapfkc/import/libmrp_import.hpp"
#include "xml_input.hpp"

namespace mapfkc::import {

MapFileKind map_file_kind(std::string_view text) {
  const std::string_view head = trim(without_utf8_bom(text).substr(0, 256));
  if (!head.empty() && head.front() == '<') return MapFileKind::xml_grid;
  const std::vector<std::string_view> words = split_words(head.substr(0, head.find('\n')));
  // A MovingAI header; Kei18's tunnel.map (mapf-visualizer) starts at `height`.
  if (words.size() == 2 && (words.front() == "type" || words.front() == "height"))
    return MapFileKind::movingai;
  return MapFileKind::lmrp_yaml;
}

MapRef read_map_file(const std::filesystem::path& path) {
  // Refused before reading: the wordiest map format within the limits (a
  // YAML obstacle list, about a dozen bytes an obstacle) is smaller than this.
  constexpr std::size_t kMaxMapSourceBytes = static_cast<std::size_t>(limits::kMaxMapCells) * 16;
  const std::string text = read_text_file(path, kMaxMapSourceBytes);
  // A scenario is the file most often given for its map: say where each goes.
  const std::string_view head = without_utf8_bom(text).substr(0, 256);
  if (const std::vector<std::string_view> first = split_words(head.substr(0, head.find('\n')));
      first.size() == 2 && first.front() == "version" && path.extension() == ".scen") {
    throw InputError(path.string(), "",
                     "a MovingAI scenario (.scen), not a map: give the .map its lines name as "
                     "--map, the .scen as --scen (MAPF Tracker) or as `plan --instance`");
  }
  MapRef map;
  switch (map_file_kind(text)) {
    case MapFileKind::movingai:
      return map_ref_from_file(path);
    case MapFileKind::xml_grid: {
      xml::Document document;
      xml::parse(document, text, path.string());
      const pugi::xml_node map_node = document.doc.child("root").child("map");
      if (!map_node) {
        throw InputError(path.string(), "", "an XML map needs a <root><map><grid> element");
      }
      map.grid = xml::read_grid(document, map_node);
      return map;
    }
    case MapFileKind::lmrp_yaml:
      map.grid = parse_lmrp_input(text, path.string()).grid;
      return map;
  }
  return map;
}

}  // namespace mapfkc::import
