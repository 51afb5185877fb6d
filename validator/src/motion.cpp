#include "mapfkc/validator/motion.hpp"

#include <algorithm>
#include <cmath>

namespace mapfkc::validator {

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

Pose pose_on(const Piece& piece, const std::vector<State>& states, double t) {
  const auto first = static_cast<std::size_t>(piece.state);
  const std::size_t next = piece.t_end != kForever ? first + 1 : first;
  return mapfkc::pose_on(piece, states[first].heading_deg, states[next].heading_deg, t);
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
    static_cast<MotionPiece&>(piece) = segment_piece(states[segment_], states[segment_ + 1]);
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
