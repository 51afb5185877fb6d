#include "mapfkc/planner/free_space.hpp"

#include "mapfkc/planner/direction.hpp"

namespace mapfkc::planner {

FreeSpace::FreeSpace(const Grid& grid, double radius_m) : fit_(grid, radius_m) {
  label_parts(grid);
}

// Flood fill over the free moves (a move clear one way is clear the other).
void FreeSpace::label_parts(const Grid& grid) {
  part_.assign(static_cast<std::size_t>(grid.cell_count()), -1);
  std::vector<int> stack;
  std::int32_t parts = 0;
  for (int first = 0; first < grid.cell_count(); ++first) {
    if (!rest_free(first) || part_[static_cast<std::size_t>(first)] >= 0) continue;
    part_[static_cast<std::size_t>(first)] = parts;
    stack.push_back(first);
    while (!stack.empty()) {
      const int cell = stack.back();
      stack.pop_back();
      const Cell c = grid.cell(cell);
      for (int d = 0; d < kDirections; ++d) {
        if (!move_free(cell, d)) continue;
        const int next = grid.index({c.x + kDirX[d], c.y + kDirY[d]});
        if (part_[static_cast<std::size_t>(next)] >= 0) continue;
        part_[static_cast<std::size_t>(next)] = parts;
        stack.push_back(next);
      }
    }
    ++parts;
  }
}

}  // namespace mapfkc::planner
