#include "mapfkc/import/classical_path.hpp"

#include <cmath>
#include <numbers>

#include "mapfkc/format/model.hpp"
#include "mapfkc/format/motion.hpp"

namespace mapfkc::import {
namespace {

constexpr double kEps = 1e-9;

bool same_point(const TickPose& a, const TickPose& b) {
  return std::abs(a.x - b.x) <= kEps && std::abs(a.y - b.y) <= kEps;
}

bool same_heading(double a, double b) { return std::abs(turn_angle_deg(a, b)) <= kEps; }

double direction_of(const TickPose& from, const TickPose& to) {
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  if (std::abs(dy) <= kEps) return dx > 0 ? kHeadingEast : kHeadingWest;
  if (std::abs(dx) <= kEps) return dy > 0 ? kHeadingSouth : kHeadingNorth;
  return normalized_heading(std::atan2(dy, dx) * 180.0 / std::numbers::pi);
}

bool at_cell_centre(const TickPose& p) {
  return std::abs(p.x - std::round(p.x)) <= kEps && std::abs(p.y - std::round(p.y)) <= kEps;
}

bool at_quarter_turn(double heading) {
  return std::abs(heading / 90.0 - std::round(heading / 90.0)) <= kEps;
}

/// Walks the ticks once, writing a state wherever the motion changes.
class PoseWriter {
 public:
  PoseWriter(const std::vector<TickPose>& poses, double tick_s, StraightRuns runs)
      : p_(poses),
        tick_(tick_s),
        oriented_(poses.front().heading_deg.has_value()),
        merge_(runs == StraightRuns::one_piece) {}

  std::vector<State> run() {
    const std::size_t last = p_.size() - 1;
    heading_ = oriented_ ? declared(0) : first_direction();
    push(0, 0.0);
    std::size_t k = 0;
    while (k < last) {
      if (waits(k)) {
        k = wait_from(k);
      } else if (turns(k)) {
        k = turn_from(k);
      } else {
        move(k);
        ++k;
      }
    }
    stop(last);
    states_.shrink_to_fit();  // runs of 10 000 agents keep every state for the validator
    return std::move(states_);
  }

 private:
  double declared(std::size_t k) const { return normalized_heading(*p_[k].heading_deg); }
  bool still(std::size_t k) const { return same_point(p_[k], p_[k + 1]); }
  bool waits(std::size_t k) const {
    return still(k) && (!oriented_ || same_heading(declared(k), declared(k + 1)));
  }
  bool turns(std::size_t k) const { return still(k) && !waits(k); }
  double speed_of(std::size_t k) const {
    return std::hypot(p_[k + 1].x - p_[k].x, p_[k + 1].y - p_[k].y) / tick_;
  }
  bool same_speed(double a, double b) const {
    return std::abs(a - b) <= kEps * std::max(1.0, std::abs(b));
  }

  double first_direction() const {
    for (std::size_t k = 0; k + 1 < p_.size(); ++k) {
      if (!still(k)) return direction_of(p_[k], p_[k + 1]);
    }
    return kHeadingEast;
  }

  void push(std::size_t k, double v) {
    states_.push_back({static_cast<double>(k) * tick_, p_[k].x, p_[k].y, heading_, v});
  }
  void stop(std::size_t k) {
    if (speed_ > 0.0) push(k, 0.0);
    speed_ = 0.0;
  }

  /// Waits from tick k to the last tick of the run; without declared
  /// headings the agent turns during the wait to face its next move.
  std::size_t wait_from(std::size_t k) {
    stop(k);
    const std::size_t last = p_.size() - 1;
    std::size_t end = k + 1;
    while (end < last && waits(end)) ++end;
    if (!oriented_ && end < last && !still(end)) heading_ = direction_of(p_[end], p_[end + 1]);
    push(end, 0.0);
    return end;
  }

  /// Turns in place, one state per quarter turn or change of turn rate.
  std::size_t turn_from(std::size_t k) {
    stop(k);
    const std::size_t last = p_.size() - 1;
    const double step = turn_angle_deg(declared(k), declared(k + 1));
    std::size_t end = k;
    do {
      heading_ = declared(end + 1);
      ++end;
    } while (end < last && !at_quarter_turn(heading_) && turns(end) &&
             std::abs(turn_angle_deg(declared(end), declared(end + 1)) - step) <= kEps);
    push(end, 0.0);
    return end;
  }

  bool continues(std::size_t k, double direction, double speed) const {
    return k + 1 < p_.size() - 1 && !still(k + 1) &&
           same_heading(direction_of(p_[k + 1], p_[k + 2]), direction) &&
           same_speed(speed_of(k + 1), speed);
  }

  void move(std::size_t k) {
    const double direction = direction_of(p_[k], p_[k + 1]);
    const double speed = speed_of(k);
    if (speed_ > 0.0 && !same_heading(direction, heading_)) stop(k);
    if (speed_ > 0.0 && !same_speed(speed, speed_)) {
      speed_ = speed;
      push(k, speed_);  // a speed jump while moving
    }
    if (speed_ == 0.0) {
      if (!same_heading(direction, heading_)) {
        heading_ = direction;
        push(k, 0.0);  // an instant turn
      }
      speed_ = speed;
      push(k, speed_);  // start: a speed jump up
    }
    if (oriented_ && !same_heading(declared(k + 1), direction)) {
      push(k + 1, speed_);
      stop(k + 1);
      heading_ = declared(k + 1);
      push(k + 1, 0.0);  // the file's heading after the move: an instant turn
      return;
    }
    if ((!merge_ && at_cell_centre(p_[k + 1])) || !continues(k, direction, speed_))
      push(k + 1, speed_);
  }

  const std::vector<TickPose>& p_;
  double tick_;
  bool oriented_;
  bool merge_;
  double heading_ = kHeadingEast;
  double speed_ = 0.0;
  std::vector<State> states_;
};

TickPose pose_of(Cell c) {
  return {static_cast<double>(c.x), static_cast<double>(c.y), std::nullopt};
}

}  // namespace

std::vector<State> pose_path_states(const std::vector<TickPose>& poses, double tick_s,
                                    StraightRuns runs) {
  return PoseWriter(poses, tick_s, runs).run();
}

std::vector<State> classical_path_states(const std::vector<Cell>& path, double dt_s) {
  std::vector<TickPose> poses;
  poses.reserve(path.size());
  for (Cell c : path) poses.push_back(pose_of(c));
  return pose_path_states(poses, dt_s);
}

std::vector<State> oriented_path_states(const std::vector<OrientedCell>& path, double dt_s) {
  std::vector<TickPose> poses;
  poses.reserve(path.size());
  for (const OrientedCell& c : path) {
    TickPose p = pose_of(c.cell);
    p.heading_deg = c.heading_deg;
    poses.push_back(p);
  }
  return pose_path_states(poses, dt_s);
}

}  // namespace mapfkc::import
