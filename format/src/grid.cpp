#include "mapfkc/format/grid.hpp"

#include <cassert>
#include <utility>

namespace mapfkc {

Grid::Grid(std::vector<std::string> rows) : rows_(std::move(rows)) {
  height_ = static_cast<int>(rows_.size());
  width_ = height_ == 0 ? 0 : static_cast<int>(rows_.front().size());
  passable_.reserve(static_cast<std::size_t>(width_) * height_);
  for (const std::string& row : rows_) {
    assert(static_cast<int>(row.size()) == width_);
    for (char c : row) passable_.push_back(passable_char(c) ? 1 : 0);
  }
}

}  // namespace mapfkc
