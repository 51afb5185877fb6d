#include "mapfkc/validator/motion.hpp"

#include <algorithm>
#include <cmath>

namespace mapfkc::validator {

Point Piece::at(double t) const {
  if (in_place()) return origin;
  const double s = arc(t - t_begin);
  return {origin.x + dir_x * s, origin.y + dir_y * s};
}

std::pair<double, double> Piece::arc_range() const {
  if (in_place() || t_end == kForever) return {0.0, 0.0};
  const double duration = t_end - t_begin;
  double lo = std::min(0.0, arc(duration));
  double hi = std::max(0.0, arc(duration));
  if (c2 != 0.0) {
    const double turning = -c1 / (2.0 * c2);
    if (turning > 0.0 && turning < duration) {
      lo = std::min(lo, arc(turning));
      hi = std::max(hi, arc(turning));
    }
  }
  return {lo, hi};
}

namespace {

void set_box(Piece& piece) {
  const auto [s_lo, s_hi] = piece.arc_range();
  const double x0 = piece.origin.x + piece.dir_x * s_lo;
  const double x1 = piece.origin.x + piece.dir_x * s_hi;
  const double y0 = piece.origin.y + piece.dir_y * s_lo;
  const double y1 = piece.origin.y + piece.dir_y * s_hi;
  const double r = piece.radius_m;
  piece.box = {std::min(x0, x1) - r, std::min(y0, y1) - r, std::max(x0, x1) + r,
               std::max(y0, y1) + r};
}

/// The piece between states a and b (t_b > t_a).
Piece segment_piece(const State& a, const State& b) {
  Piece piece;
  piece.t_begin = a.t;
  piece.t_end = b.t;
  piece.origin = {a.x, a.y};
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double length = std::hypot(dx, dy);
  if (length == 0.0) return piece;
  piece.dir_x = dx / length;
  piece.dir_y = dy / length;
  const double duration = b.t - a.t;
  const double by_speeds = 0.5 * (a.v + b.v) * duration;
  if (by_speeds > 0.0) {
    // Exactly the kinematic law when the length matches the speeds.
    const double scale = length / by_speeds;
    piece.c1 = a.v * scale;
    piece.c2 = 0.5 * (b.v - a.v) / duration * scale;
  } else {
    piece.c1 = length / duration;
  }
  return piece;
}

}  // namespace

std::vector<Piece> build_pieces(const Plan& plan, const std::vector<AgentLimits>& limits) {
  std::vector<Piece> pieces;
  pieces.reserve(plan.state_count() + plan.agents.size());
  for (std::size_t i = 0; i < plan.agents.size(); ++i) {
    const std::vector<State>& states = plan.agents[i].states;
    const double radius = limits[i].model.radius_m;
    auto add = [&](Piece piece, std::size_t k) {
      piece.radius_m = radius;
      piece.agent = static_cast<int>(i);
      piece.state = static_cast<int>(k);
      set_box(piece);
      pieces.push_back(piece);
    };
    for (std::size_t k = 0; k + 1 < states.size(); ++k) {
      if (states[k + 1].t > states[k].t) add(segment_piece(states[k], states[k + 1]), k);
    }
    if (states.empty()) continue;
    Piece parked;
    parked.t_begin = states.back().t;
    parked.t_end = kForever;
    parked.origin = {states.back().x, states.back().y};
    add(parked, states.size() - 1);
  }
  return pieces;
}

}  // namespace mapfkc::validator
