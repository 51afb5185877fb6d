// How a JSON file names its map (formats.md, "Maps"): a path relative to the
// file's folder, or the map embedded. Both are kept so that writing a file
// elsewhere re-targets the path and an embedded map stays embedded.
#pragma once

#include <filesystem>

#include "mapfkc/format/grid.hpp"

namespace mapfkc {

struct MapRef {
  std::filesystem::path file;  // absolute path of the .map file; empty when embedded
  Grid grid;

  bool embedded() const { return file.empty(); }
};

/// A map reference to a .map file read from disk.
MapRef map_ref_from_file(const std::filesystem::path& map_file);

}  // namespace mapfkc
