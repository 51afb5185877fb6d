// How the executor names places and times in its messages.
#pragma once

#include <cstdio>
#include <string>

#include "mapfkc/format/grid.hpp"

namespace mapfkc::execute {

inline std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

inline std::string cell_text(Cell c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}

inline std::string point_text(Point p) {
  return "(" + number_text(p.x) + ", " + number_text(p.y) + ")";
}

}  // namespace mapfkc::execute
