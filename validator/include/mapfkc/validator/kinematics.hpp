// The per-agent half of the validator: time order, speed, acceleration,
// consistency of each segment's length with its speeds, headings, turns in
// place, start and goal (formats.md, "Plan" and "Feasibility").
#pragma once

#include <vector>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/validator/motion.hpp"

namespace mapfkc::validator {

/// Appends every kinematic violation of one agent to `out`, in state order.
void check_kinematics(const PlanAgent& agent, const AgentLimits& limits,
                      std::vector<Violation>& out);

/// The smaller angle between two headings, degrees in [0, 180].
double heading_difference(double a_deg, double b_deg);

}  // namespace mapfkc::validator
