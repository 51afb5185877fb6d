#include "mapfkc/generate/instance_generator.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <unordered_set>

#include "mapfkc/format/input_error.hpp"
#include "mapfkc/format/random.hpp"

namespace mapfkc::generate {
namespace {

constexpr std::array<Cell, 4> kSteps{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};

// Labels the connected components of free cells that are not endpoints.
std::vector<int> label_components(const Grid& grid, const std::vector<char>& endpoint) {
  std::vector<int> label(static_cast<std::size_t>(grid.cell_count()), -1);
  std::deque<int> queue;
  int next = 0;
  for (int i = 0; i < grid.cell_count(); ++i) {
    if (label[static_cast<std::size_t>(i)] >= 0 || endpoint[static_cast<std::size_t>(i)] ||
        !grid.passable(grid.cell(i)))
      continue;
    label[static_cast<std::size_t>(i)] = next;
    queue.push_back(i);
    while (!queue.empty()) {
      const Cell c = grid.cell(queue.front());
      queue.pop_front();
      for (Cell d : kSteps) {
        const Cell n{c.x + d.x, c.y + d.y};
        if (!grid.passable(n)) continue;
        const auto j = static_cast<std::size_t>(grid.index(n));
        if (label[j] >= 0 || endpoint[j]) continue;
        label[j] = next;
        queue.push_back(grid.index(n));
      }
    }
    ++next;
  }
  return label;
}

bool adjacent(Cell a, Cell b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y) == 1; }

// The components next to an endpoint cell.
std::array<int, 4> neighbour_components(const Grid& grid, const std::vector<int>& label, Cell c) {
  std::array<int, 4> out{-1, -1, -1, -1};
  for (std::size_t k = 0; k < kSteps.size(); ++k) {
    const Cell n{c.x + kSteps[k].x, c.y + kSteps[k].y};
    if (grid.passable(n)) out[k] = label[static_cast<std::size_t>(grid.index(n))];
  }
  return out;
}

}  // namespace

std::vector<std::size_t> ill_formed_agents(const Grid& grid,
                                           const std::vector<InstanceAgent>& agents) {
  std::vector<char> endpoint(static_cast<std::size_t>(grid.cell_count()), 0);
  for (const InstanceAgent& a : agents) {
    endpoint[static_cast<std::size_t>(grid.index(a.start))] = 1;
    endpoint[static_cast<std::size_t>(grid.index(a.goal))] = 1;
  }
  const std::vector<int> label = label_components(grid, endpoint);
  std::vector<std::size_t> bad;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const InstanceAgent& a = agents[i];
    if (a.start == a.goal || adjacent(a.start, a.goal)) continue;
    const auto from = neighbour_components(grid, label, a.start);
    const auto to = neighbour_components(grid, label, a.goal);
    const bool linked = std::any_of(from.begin(), from.end(), [&](int c) {
      return c >= 0 && std::find(to.begin(), to.end(), c) != to.end();
    });
    if (!linked) bad.push_back(i);
  }
  return bad;
}

Instance generate_instance(const MapRef& map, const InstanceSpec& spec) {
  const Grid& grid = map.grid;
  std::vector<int> free_cells;
  std::vector<int> task_cells;  // pods and stations
  for (int i = 0; i < grid.cell_count(); ++i) {
    const Cell c = grid.cell(i);
    if (!grid.passable(c)) continue;
    free_cells.push_back(i);
    bool pod = false;
    for (Cell d : kSteps) {
      const Cell n{c.x + d.x, c.y + d.y};
      pod = pod || (grid.in_bounds(n) && !grid.passable(n));
    }
    if (c.x == 0 || pod) task_cells.push_back(i);
  }
  if (spec.agents < 1) throw InputError("instance", "", "the number of agents must be at least 1");
  if (task_cells.empty())
    throw InputError("instance", "", "the map has no pods or stations to place agents at");
  if (static_cast<std::size_t>(spec.agents) * 2 > free_cells.size()) {
    throw InputError("instance", "",
                     "the map has " + std::to_string(free_cells.size()) +
                         " free cells, too few for " + std::to_string(spec.agents) + " agents");
  }

  Instance instance;
  instance.map = map;
  instance.model = spec.model;
  SplitMix64 rng(spec.seed);
  std::unordered_set<int> used;  // every start and goal so far
  constexpr int kAttemptsPerAgent = 2000;
  for (int id = 0; id < spec.agents; ++id) {
    bool placed = false;
    for (int attempt = 0; attempt < kAttemptsPerAgent && !placed; ++attempt) {
      const bool task_at_start = rng.below(2) == 0;
      const int task = task_cells[rng.below(task_cells.size())];
      const int other = free_cells[rng.below(free_cells.size())];
      const int heading = 90 * static_cast<int>(rng.below(4));
      if (task == other || used.count(task) || used.count(other)) continue;
      InstanceAgent a;
      a.id = id;
      a.start = grid.cell(task_at_start ? task : other);
      a.goal = grid.cell(task_at_start ? other : task);
      a.heading_deg = heading;
      instance.agents.push_back(a);
      if (ill_formed_agents(grid, instance.agents).empty()) {
        used.insert(task);
        used.insert(other);
        placed = true;
      } else {
        instance.agents.pop_back();
      }
    }
    if (!placed) {
      throw InputError("instance", "",
                       "could not place agent " + std::to_string(id) + " of " +
                           std::to_string(spec.agents) +
                           " keeping the instance well-formed; the map is too crowded");
    }
  }
  return instance;
}

}  // namespace mapfkc::generate
