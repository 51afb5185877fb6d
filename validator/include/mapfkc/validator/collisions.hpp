// The broad phase of the agent–agent check: a sweep over time (the agents'
// piece streams merged by start time) with a uniform spatial grid of the
// pieces still in progress, so that only pieces that overlap in time and come
// near in space reach the exact test (contact.hpp). Cost about n log n in the
// number of pieces; memory for the pieces in progress only.
#pragma once

#include <cstddef>
#include <vector>

#include "mapfkc/validator/contact.hpp"
#include "mapfkc/validator/motion.hpp"

namespace mapfkc::validator {

/// One contact episode of two agents (indices into Plan::agents, a < b),
/// merged across the consecutive windows it spans.
struct PairContact {
  int agent_a = 0;
  int agent_b = 0;
  Contact contact;
};

struct CollisionSearch {
  std::vector<PairContact> episodes;  // by pair, then time
  std::size_t candidate_pairs = 0;    // piece pairs sharing a grid cell
  std::size_t exact_tests = 0;        // pairs that reached the polynomial test
};

/// `area` is where the agents are expected (the map); pieces outside it are
/// still checked, in the grid's border cells. `max_radius_m` bounds every
/// agent's radius (it sizes the grid).
CollisionSearch find_collisions(std::vector<AgentPieces> agents, Box area, double max_radius_m,
                                double tolerance);

}  // namespace mapfkc::validator
