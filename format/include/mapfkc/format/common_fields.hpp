// Reading and writing the pieces every mapfkc JSON file shares: the "map"
// field (a relative path or an embedded grid) and the "model" object.
#pragma once

#include <filesystem>

#include "mapfkc/format/json_cursor.hpp"
#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/format/model.hpp"

namespace mapfkc {

/// `json_file` is the file holding the field; a path is relative to its folder.
MapRef read_map_field(const JsonCursor& field, const std::filesystem::path& json_file);
/// The "map" value for a file written at `out_file`: the path re-targeted
/// relative to its folder, or the embedded grid.
Json map_field_json(const MapRef& map, const std::filesystem::path& out_file);

Model read_model(const JsonCursor& field);
Json model_json(const Model& model);

/// A heading: degrees (a number in [0, 360)) or a letter E, S, W, N.
double read_heading(const JsonCursor& field);
/// A cell written as [x, y] with integer coordinates.
Cell read_cell(const JsonCursor& field);
Point read_point(const JsonCursor& field);

}  // namespace mapfkc
