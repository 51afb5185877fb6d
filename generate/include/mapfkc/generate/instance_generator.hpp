// Paper-style instances (Setup section): each agent has its start or its
// goal at a pod (a free cell next to a shelf) or at a station (column 0);
// random headings; the instance is always well-formed.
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
/// agents well-formed. The same map and spec give the same instance.
Instance generate_instance(const MapRef& map, const InstanceSpec& spec);

/// Indices of agents with no path from start to goal that avoids every other
/// agent's start and goal (empty: the instance is well-formed).
std::vector<std::size_t> ill_formed_agents(const Grid& grid,
                                           const std::vector<InstanceAgent>& agents);

}  // namespace mapfkc::generate
