// When each violation of a report is shown in a replay: from its time to
// its end (a contact episode's t_end, or the end of the faulty segment),
// and at least `min_display_s` so that an instantaneous one is seen.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"

namespace mapfkc::render {

class ViolationTimeline {
 public:
  /// `report` may be null (no violations). Keeps pointers into `report`.
  ViolationTimeline(const Report* report, const Plan& plan, double min_display_s);

  /// The violations showing at `t`, in the report's order. Moves a cursor
  /// from the previous call, so increasing times cost O(changes).
  const std::vector<const Violation*>& at(double t);

 private:
  struct Span {
    double begin = 0.0;
    double end = 0.0;
    const Violation* violation = nullptr;
  };
  std::vector<Span> spans_;        // by begin, then report order
  std::size_t next_ = 0;           // first span not yet begun
  std::vector<std::size_t> open_;  // begun spans not yet known to be over, ascending
  std::vector<const Violation*> showing_;
  double last_t_ = 0.0;
};

/// One line for people: "collision: agents 3 and 7, distance 0.71 m < 1.00 m".
std::string describe_violation(const Violation& violation);

}  // namespace mapfkc::render
