// The warehouse maps of the paper's Setup section: blocks of shelves laid
// out in a regular grid, column 0 kept free as the column of stations.
// The layout rule is stated in docs/maps.md.
#pragma once

#include <optional>
#include <string>

#include "mapfkc/format/grid.hpp"

namespace mapfkc::generate {

struct WarehouseLayout {
  int blocks_x = 5;      // blocks across (columns of blocks)
  int blocks_y = 5;      // blocks down (rows of blocks)
  int block_width = 5;   // cells, along x
  int block_height = 2;  // cells, along y
  int width = 46;        // map width in cells
  int height = 24;       // map height in cells
};

/// The paper's Map1, Map2 or Map3 ("map1", "map2", "map3"); nullopt otherwise.
std::optional<WarehouseLayout> warehouse_preset(const std::string& name);

/// The size a layout has with aisles of `aisle` cells around every block
/// (plus the station column). InputError (file "layout") naming that size
/// when it is above limits::kMaxMapSide a side.
WarehouseLayout layout_with_aisle(int blocks_x, int blocks_y, int block_width, int block_height,
                                  int aisle);

/// Builds the grid; InputError (file "layout") when the blocks do not fit.
Grid warehouse_map(const WarehouseLayout& layout);

}  // namespace mapfkc::generate
