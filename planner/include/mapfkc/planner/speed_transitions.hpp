// The speed levels V = {0, stp, ..., floor(v_max/stp)·stp} and the one-cell
// moves between them, precomputed once per (model, speed step): Eqs. (1)-(3)
// of the paper (Section 4, preComputeSpeedTransitions) and its t_{0,0}. The
// fixed-speed baseline of the evaluation (Ma et al. 2019: speed set {V},
// unlimited acceleration) is a table of the same shape.
#pragma once

#include <cassert>
#include <cstddef>
#include <span>
#include <vector>

namespace mapfkc::planner {

/// The distance between the centres of neighbouring cells, d of Eq. (2).
inline constexpr double kCellM = 1.0;

/// One constant-acceleration piece of a move, measured from its departure.
struct Phase {
  double t_begin = 0.0, t_end = 0.0;  // s since departure
  double s_begin = 0.0, s_end = 0.0;  // m along the move
  double v_begin = 0.0, v_end = 0.0;  // m/s
};

/// A move over one cell from speed level `from` to speed level `to`.
struct Transition {
  int from = 0;
  int to = 0;
  double duration_s = 0.0;
  /// One phase (Eq. 2); two for 0 -> 0 (accelerate at a_max, decelerate at
  /// d_max); three when that triangle would exceed v_max (a cruise between).
  /// In the fixed-speed table a phase may start or end at a speed other than
  /// the level's: the speed jumps there (infinite acceleration).
  std::vector<Phase> phases;
};

/// Bounds on a kinematic table, checked before anything is allocated: the
/// paper's settings need at most a few dozen levels (v_max 2, step 0.1: 21)
/// and a few hundred transitions.
inline constexpr int kMaxSpeedLevels = 1000;
inline constexpr std::size_t kMaxTransitions = 100000;

class SpeedTransitions {
 public:
  /// What kinematic() refuses, without building the table: InputError when
  /// the step is not in (0, v_max], a limit is not positive, or the table
  /// would pass kMaxSpeedLevels or kMaxTransitions.
  static void check_kinematic(double v_max, double a_max, double d_max, double speed_step);
  /// The kinematic table; InputError as check_kinematic().
  static SpeedTransitions kinematic(double v_max, double a_max, double d_max, double speed_step);
  /// The baseline: one level (at rest between moves), each move one cell at
  /// `speed` with instant starts and stops.
  static SpeedTransitions fixed_speed(double speed);

  /// Speed of each level in m/s; level 0 is at rest.
  const std::vector<double>& speeds() const { return speeds_; }
  int level_count() const { return static_cast<int>(speeds_.size()); }
  /// The transitions leaving level `from`, in order of their target level.
  /// (Here, not in the .cpp: the search asks for every node it expands.)
  std::span<const Transition> from(int level) const {
    assert(level >= 0 && level < level_count());
    return std::span<const Transition>(transitions_)
        .subspan(static_cast<std::size_t>(first_[static_cast<std::size_t>(level)]),
                 static_cast<std::size_t>(first_[static_cast<std::size_t>(level) + 1] -
                                          first_[static_cast<std::size_t>(level)]));
  }
  /// Every transition, grouped by `from`; from(i) is a part of it.
  std::span<const Transition> all() const { return transitions_; }
  int index_of(const Transition& t) const { return static_cast<int>(&t - transitions_.data()); }

  /// The limits the table was built for; a_max/d_max are kInfinity for the
  /// baseline and top_speed is its V.
  double top_speed() const { return top_speed_; }
  double a_max() const { return a_max_; }
  double d_max() const { return d_max_; }

 private:
  std::vector<double> speeds_;
  std::vector<Transition> transitions_;  // grouped by `from`
  std::vector<int> first_;               // transitions_ of level i: [first_[i], first_[i+1])
  double top_speed_ = 0.0;
  double a_max_ = 0.0;
  double d_max_ = 0.0;
};

/// t_{0,0} of the paper: rest to rest over `distance_m`, accelerating at a_max
/// then decelerating at d_max, with a cruise at v_max if the peak would
/// exceed it. Returns its phases.
std::vector<Phase> rest_to_rest_phases(double distance_m, double v_max, double a_max, double d_max);

}  // namespace mapfkc::planner
