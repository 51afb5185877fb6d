#include "disk_placement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>

#include "mapfkc/format/direction.hpp"

namespace mapfkc::generate {

double widest_radius(const Grid& grid, double below) {
  double widest = 0.0;
  const int k = static_cast<int>(std::ceil(below + 0.5));
  for (int i = 0; i < grid.cell_count(); ++i) {
    const Cell c = grid.cell(i);
    if (!grid.passable(c)) continue;
    double clearance = below;
    for (int by = c.y - k; by <= c.y + k; ++by) {
      for (int bx = c.x - k; bx <= c.x + k; ++bx) {
        if (!grid.passable(bx, by))
          clearance = std::min(clearance, segment_to_square(c, c, bx, by));
      }
    }
    widest = std::max(widest, clearance);
  }
  return widest;
}

DiskPlacement::DiskPlacement(const Grid& grid, const DiskFit& fit, double radius_m)
    : grid_(grid),
      fit_(fit),
      by_(static_cast<std::size_t>(grid.cell_count())),
      label_(static_cast<std::size_t>(grid.cell_count()), -1) {
  const double reach = 2.0 * radius_m;
  const int k = static_cast<int>(std::ceil(reach));
  for (int dy = -k; dy <= k; ++dy) {
    for (int dx = -k; dx <= k; ++dx) {
      // Whole-number squared distances: 1e-9 forgives 2R given in decimals.
      if (double(dx) * dx + double(dy) * dy < reach * reach - 1e-9) zone_.push_back({dx, dy});
    }
  }
  relabel();
}

bool DiskPlacement::free_for_endpoint(int cell) const {
  return fit_.rests(cell) && by_[static_cast<std::size_t>(cell)].empty();
}

void DiskPlacement::close(const InstanceAgent& a, std::size_t agent, bool add) {
  for (const Cell end : {a.start, a.goal}) {
    for (const Cell z : zone_) {
      const Cell c{end.x + z.x, end.y + z.y};
      if (!grid_.in_bounds(c)) continue;
      auto& list = by_[static_cast<std::size_t>(grid_.index(c))];
      if (add) {
        list.push_back(agent);
      } else {
        list.erase(std::find(list.begin(), list.end(), agent));
      }
    }
  }
}

void DiskPlacement::add_all(const std::vector<InstanceAgent>& agents) {
  for (const InstanceAgent& a : agents) close(a, agents_++, true);
  relabel();
}

bool DiskPlacement::endpoints_fit(const std::vector<InstanceAgent>& agents, std::size_t i) const {
  for (const Cell end : {agents[i].start, agents[i].goal}) {
    if (!open_to(grid_.index(end), i)) return false;
  }
  return true;
}

bool DiskPlacement::try_add(std::vector<InstanceAgent>& agents, const InstanceAgent& a,
                            long max_lost_cycles) {
  if (!free_for_endpoint(grid_.index(a.start)) || !free_for_endpoint(grid_.index(a.goal)))
    return false;
  const std::vector<int> before = label_;
  const long cycles_before = cycles_;
  agents.push_back(a);
  close(a, agents_++, true);
  relabel();
  bool ok = cycles_before - cycles_ <= max_lost_cycles;
  for (std::size_t i = 0; i < agents.size() && ok; ++i) ok = linked(agents, i);
  if (ok) return true;
  agents.pop_back();
  close(a, --agents_, false);
  label_ = before;
  cycles_ = cycles_before;
  return false;
}

bool DiskPlacement::open_to(int cell, std::size_t agent) const {
  const auto& list = by_[static_cast<std::size_t>(cell)];
  return fit_.rests(cell) &&
         std::all_of(list.begin(), list.end(), [&](std::size_t a) { return a == agent; });
}

// Components over the fitting moves of the cells no endpoint closes.
void DiskPlacement::relabel() {
  std::fill(label_.begin(), label_.end(), -1);
  std::deque<int> queue;
  int next = 0;
  long cells = 0;
  long moves = 0;  // each counted from both ends
  for (int i = 0; i < grid_.cell_count(); ++i) {
    if (label_[static_cast<std::size_t>(i)] >= 0 || !fit_.rests(i) ||
        !by_[static_cast<std::size_t>(i)].empty())
      continue;
    label_[static_cast<std::size_t>(i)] = next;
    queue.push_back(i);
    while (!queue.empty()) {
      const int cell = queue.front();
      queue.pop_front();
      ++cells;
      const Cell c = grid_.cell(cell);
      for (int d = 0; d < 4; ++d) {
        if (!fit_.moves(cell, d)) continue;
        const int n = grid_.index(next_cell(c, kGridDirections[static_cast<std::size_t>(d)]));
        if (!by_[static_cast<std::size_t>(n)].empty()) continue;
        ++moves;
        if (label_[static_cast<std::size_t>(n)] >= 0) continue;
        label_[static_cast<std::size_t>(n)] = next;
        queue.push_back(n);
      }
    }
    ++next;
  }
  cycles_ = moves / 2 - cells + next;
}

// From `from` through the cells only `agent`'s own endpoints close: the
// cells reached, and the labels of the open components next to them.
void DiskPlacement::reach_from(Cell from, std::size_t agent, std::vector<int>& labels,
                               std::vector<int>& cells) const {
  cells.assign(1, grid_.index(from));
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const int cell = cells[k];
    const Cell c = grid_.cell(cell);
    for (int d = 0; d < 4; ++d) {
      if (!fit_.moves(cell, d)) continue;
      const int n = grid_.index(next_cell(c, kGridDirections[static_cast<std::size_t>(d)]));
      const int label = label_[static_cast<std::size_t>(n)];
      if (label >= 0) {
        if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
        continue;
      }
      if (!open_to(n, agent) || std::find(cells.begin(), cells.end(), n) != cells.end()) continue;
      cells.push_back(n);
    }
  }
}

bool DiskPlacement::linked(const std::vector<InstanceAgent>& agents, std::size_t i) const {
  const InstanceAgent& a = agents[i];
  std::vector<int> from_start;
  std::vector<int> from_goal;
  std::vector<int> cells;
  reach_from(a.start, i, from_start, cells);
  if (std::find(cells.begin(), cells.end(), grid_.index(a.goal)) != cells.end()) return true;
  reach_from(a.goal, i, from_goal, cells);
  return std::any_of(from_start.begin(), from_start.end(), [&](int l) {
    return std::find(from_goal.begin(), from_goal.end(), l) != from_goal.end();
  });
}

std::vector<std::size_t> ill_formed_disks(const Grid& grid, double radius_m,
                                          const std::vector<InstanceAgent>& agents) {
  const DiskFit fit(grid, radius_m);
  DiskPlacement placement(grid, fit, radius_m);
  placement.add_all(agents);
  std::vector<std::size_t> bad;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    if (!placement.endpoints_fit(agents, i) || !placement.linked(agents, i)) bad.push_back(i);
  }
  return bad;
}

}  // namespace mapfkc::generate
