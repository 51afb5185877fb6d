// Paper-style instances (Setup section): each agent has its start or its
// goal at a pod (a free cell next to a shelf) or at a station (column 0);
// random headings; the instance is always well-formed.
//
// Disks wider than half a cell (radius R > 0.5) do not fit a pod or a
// station (a cell touching a shelf or the map's edge): their task cells are
// the cells nearest to a pod or station (by steps through free cells) where
// the disk fits, every start and goal is such a fitting cell, endpoints of
// different agents are at least 2R apart, and each agent can drive from
// start to goal keeping 2R from every other agent's start and goal.
#pragma once

#include <cstdint>
#include <vector>

#include "mapfkc/format/instance.hpp"

namespace mapfkc::generate {

struct InstanceSpec {
  int agents = 20;
  std::uint64_t seed = 1;
  Model model;
};

/// Throws InputError (file "instance") if the map cannot hold that many
/// agents well-formed (saying how many it could place), or, above 0.5, if
/// no cell fits a disk of the model's radius (naming the widest the map
/// admits). The same map and spec give the same instance.
Instance generate_instance(const MapRef& map, const InstanceSpec& spec);

/// Indices of agents with no path from start to goal that avoids every other
/// agent's start and goal (empty: the instance is well-formed).
std::vector<std::size_t> ill_formed_agents(const Grid& grid,
                                           const std::vector<InstanceAgent>& agents);

/// The same for disks of radius R > 0.5: indices of agents whose start or
/// goal disk overlaps a blocked cell, the map's edge or is closer than 2R
/// to another agent's start or goal, or that cannot drive from start to
/// goal keeping 2R from every other agent's start and goal.
std::vector<std::size_t> ill_formed_disks(const Grid& grid, double radius_m,
                                          const std::vector<InstanceAgent>& agents);

}  // namespace mapfkc::generate
