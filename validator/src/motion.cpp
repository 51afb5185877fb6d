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

}  // namespace

Piece segment_piece(const State& a, const State& b) {
  Piece piece;
  piece.t_begin = a.t;
  piece.t_end = b.t;
  piece.origin = {a.x, a.y};
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double length = length_of(dx, dy);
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

double turn_angle_deg(double from, double to) {
  double d = std::fmod(to - from, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

namespace {

Pose pose_turning(const Piece& piece, double heading_from, double heading_to, double t) {
  const double t_on = std::min(t, piece.t_end);
  const double tau = t_on - piece.t_begin;
  const Point p = piece.at(t_on);
  Pose pose{p.x, p.y, heading_from, 0.0};
  if (!piece.in_place()) {
    pose.v = piece.c1 + 2.0 * piece.c2 * tau;
  } else if (piece.t_end != kForever) {
    const double fraction = tau / (piece.t_end - piece.t_begin);
    pose.heading_deg += turn_angle_deg(heading_from, heading_to) * fraction;
    pose.heading_deg = std::fmod(pose.heading_deg + 360.0, 360.0);
  }
  return pose;
}

}  // namespace

Pose pose_on(const Piece& piece, const std::vector<State>& states, double t) {
  const auto first = static_cast<std::size_t>(piece.state);
  const std::size_t next = piece.t_end != kForever ? first + 1 : first;
  return pose_turning(piece, states[first].heading_deg, states[next].heading_deg, t);
}

Pose pose_between(const State& a, const State& b, double t) {
  return pose_turning(segment_piece(a, b), a.heading_deg, b.heading_deg, t);
}

AgentPieces::AgentPieces(const PlanAgent& agent, int agent_index, double radius_m)
    : states_(&agent.states), agent_(agent_index), radius_(radius_m) {
  const std::vector<State>& states = *states_;
  if (states.empty()) {
    done_ = true;
    return;
  }
  // The pieces start at t_k for the forward segments and at the last state;
  // only if time goes backwards can that sequence decrease.
  bool increasing = true;
  double last_begin = states.front().t;
  for (std::size_t k = 0; k + 1 < states.size() && increasing; ++k) {
    if (states[k + 1].t > states[k].t) {
      increasing = states[k].t >= last_begin;
      last_begin = states[k].t;
    }
  }
  if (increasing && states.back().t >= last_begin) {
    if (!next_from_states(current_)) done_ = true;
    return;
  }
  use_sorted_ = true;
  Piece piece;
  while (next_from_states(piece)) sorted_.push_back(piece);
  std::stable_sort(sorted_.begin(), sorted_.end(),
                   [](const Piece& a, const Piece& b) { return a.t_begin < b.t_begin; });
  advance();
}

void AgentPieces::advance() {
  if (done_) return;
  if (use_sorted_) {
    if (sorted_next_ == sorted_.size()) {
      done_ = true;
    } else {
      current_ = sorted_[sorted_next_++];
    }
    return;
  }
  if (!next_from_states(current_)) done_ = true;
}

bool AgentPieces::next_from_states(Piece& out) {
  const std::vector<State>& states = *states_;
  while (segment_ + 1 < states.size() && !(states[segment_ + 1].t > states[segment_].t)) ++segment_;
  Piece piece;
  std::size_t first_state = segment_;
  if (segment_ + 1 < states.size()) {
    piece = segment_piece(states[segment_], states[segment_ + 1]);
    ++segment_;
  } else if (!parked_given_) {
    parked_given_ = true;
    first_state = states.size() - 1;
    piece.t_begin = states.back().t;
    piece.t_end = kForever;
    piece.origin = {states.back().x, states.back().y};
  } else {
    return false;
  }
  piece.radius_m = radius_;
  piece.agent = agent_;
  piece.state = static_cast<int>(first_state);
  set_box(piece);
  out = piece;
  return true;
}

std::vector<Piece> build_pieces(const Plan& plan, const std::vector<AgentLimits>& limits) {
  std::vector<Piece> pieces;
  pieces.reserve(plan.state_count() + plan.agents.size());
  for (std::size_t i = 0; i < plan.agents.size(); ++i) {
    AgentPieces agent(plan.agents[i], static_cast<int>(i), limits[i].model.radius_m);
    for (; !agent.done(); agent.advance()) pieces.push_back(agent.current());
  }
  return pieces;
}

}  // namespace mapfkc::validator
