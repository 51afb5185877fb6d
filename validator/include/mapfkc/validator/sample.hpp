// Where every agent is at given times, from the pieces the collision and
// obstacle checks sweep (motion.hpp): positions and speeds follow each
// piece's constant-acceleration law; a turn in place sweeps the smaller
// angle at a constant rate over its wait (formats.md, "Plan").
#pragma once

#include <cstddef>
#include <span>

#include "mapfkc/format/plan.hpp"

namespace mapfkc::validator {

/// Values per agent and time: x (m), y (m), heading (degrees), speed (m/s).
inline constexpr std::size_t kSampleFields = 4;

/// Samples every agent of `plan` at each of `times` (any order). `out` holds
/// times.size() × agents × kSampleFields values, row-major: time, then agent
/// in plan order, then field. An agent is NaN before its first state and
/// parked at its last state after it; at a state's time (several states at
/// one time: the last of them) it is at that state. Each agent's pieces are
/// walked once, so the cost is O(states + times · log times + times · agents).
void sample_plan(const Plan& plan, std::span<const double> times, std::span<double> out);

}  // namespace mapfkc::validator
