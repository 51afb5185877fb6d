#include "mapfkc/import/section_path.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

#include "mapfkc/format/model.hpp"
#include "mapfkc/format/motion.hpp"

namespace mapfkc::import {
namespace {

constexpr double kSameEpsilon = 1e-9;

bool same_heading(double a, double b) { return std::abs(turn_angle_deg(a, b)) < kSameEpsilon; }

double length(const Section& s) { return std::hypot(s.to.x - s.from.x, s.to.y - s.from.y); }
bool is_move(const Section& s) { return length(s) > kSameEpsilon; }

/// The direction of the first move from section `begin` on; `final_heading` when there is none.
std::optional<double> heading_after(const std::vector<Section>& sections, std::size_t begin,
                                    std::optional<double> final_heading) {
  for (std::size_t j = begin; j < sections.size(); ++j) {
    if (is_move(sections[j])) return travel_heading(sections[j].from, sections[j].to);
  }
  return final_heading;
}

}  // namespace

double travel_heading(Point a, Point b) {
  return normalized_heading(std::atan2(b.y - a.y, b.x - a.x) * 180.0 / std::numbers::pi);
}

double heading_from_y_up(double degrees_ccw) { return normalized_heading(-degrees_ccw); }

std::vector<State> section_states(const std::vector<Section>& sections,
                                  std::optional<double> start_heading,
                                  std::optional<double> final_heading) {
  assert(!sections.empty());
  double heading = kHeadingEast;
  if (start_heading) {
    heading = normalized_heading(*start_heading);
  } else if (const std::optional<double> first = heading_after(sections, 0, {})) {
    heading = *first;
  }
  double t = 0.0;
  Point at = sections.front().from;
  double speed = 0.0;
  bool moving = false;
  std::vector<State> states{{t, at.x, at.y, heading, 0.0}};
  auto push = [&](double v) { states.push_back({t, at.x, at.y, heading, v}); };
  auto stop = [&] {
    if (moving) push(0.0);
    moving = false;
  };
  for (std::size_t k = 0; k < sections.size(); ++k) {
    const Section& s = sections[k];
    if (!is_move(s)) {
      stop();
      const double target = heading_after(sections, k + 1, final_heading).value_or(heading);
      if (s.duration_s <= 0.0 && same_heading(target, heading)) continue;
      t += s.duration_s;
      heading = same_heading(target, heading) ? heading : normalized_heading(target);
      push(0.0);
      continue;
    }
    const double direction = travel_heading(s.from, s.to);
    const double v = length(s) / s.duration_s;
    if (moving && (!same_heading(direction, heading) || std::fabs(v - speed) > kSameEpsilon)) {
      stop();
    }
    if (!moving) {
      if (!same_heading(direction, heading)) {
        heading = direction;
        push(0.0);  // an instant turn
      }
      heading = direction;
      speed = v;
      push(speed);  // a speed jump up
      moving = true;
    }
    t += s.duration_s;
    at = s.to;
    push(speed);
  }
  stop();
  return states;
}

}  // namespace mapfkc::import
