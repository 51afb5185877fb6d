// A plan made up for the renderer's tests and benchmark, without a planner:
// agents shuttle back and forth along the fully free rows (aisles) of a map
// with trapezoidal speed profiles and 180° turns in place, spaced so that
// agents in one aisle never meet.
#pragma once

#include <cstddef>

#include "mapfkc/format/plan.hpp"

namespace mapfkc::test {

/// Up to `agents` agents over the aisles of `map`, moving for `duration_s`.
/// Row r of the aisles waits r mod 4 seconds before starting, so that the
/// frame mixes stopped, accelerating, cruising and braking agents.
Plan aisle_plan(const MapRef& map, std::size_t agents, double duration_s, const Model& model = {});

}  // namespace mapfkc::test
