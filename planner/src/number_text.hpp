// Numbers in error messages as people write them ("2.5", not "2.500000").
#pragma once

#include <sstream>
#include <string>

namespace mapfkc::planner {

inline std::string number_text(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

}  // namespace mapfkc::planner
