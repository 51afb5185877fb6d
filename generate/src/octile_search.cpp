#include "mapfkc/generate/octile_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <queue>

namespace mapfkc::generate {
namespace {

const double kDiagonal = std::sqrt(2.0);

double octile(Cell a, Cell b) {
  const int dx = std::abs(a.x - b.x);
  const int dy = std::abs(a.y - b.y);
  return std::abs(dx - dy) + kDiagonal * std::min(dx, dy);
}

struct Entry {
  double f;  // g + octile distance to the goal
  double g;
  int cell;
  // The queue's top is the smallest f; among equal f the largest g (the
  // one nearest the goal), then the smallest cell, so runs are repeatable.
  bool operator>(const Entry& o) const {
    if (f != o.f) return f > o.f;
    if (g != o.g) return g < o.g;
    return cell > o.cell;
  }
};

}  // namespace

OctileSearch::OctileSearch(const Grid& grid)
    : grid_(grid),
      g_(static_cast<std::size_t>(grid.cell_count()), 0.0),
      seen_(static_cast<std::size_t>(grid.cell_count()), 0),
      closed_(static_cast<std::size_t>(grid.cell_count()), 0) {}

double OctileSearch::length(Cell start, Cell goal) {
  expanded_ = 0;
  if (!grid_.passable(start) || !grid_.passable(goal)) return -1.0;
  if (++search_ == 0) {  // the stamps wrapped around: start them afresh
    std::fill(seen_.begin(), seen_.end(), 0);
    search_ = 1;
  }
  const auto visit = [&](int cell, double g) {
    const auto i = static_cast<std::size_t>(cell);
    if (seen_[i] == search_ && (closed_[i] || g_[i] <= g)) return false;
    if (seen_[i] != search_) closed_[i] = 0;
    seen_[i] = search_;
    g_[i] = g;
    return true;
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  visit(grid_.index(start), 0.0);
  open.push({octile(start, goal), 0.0, grid_.index(start)});
  const int target = grid_.index(goal);
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    const auto i = static_cast<std::size_t>(e.cell);
    if (closed_[i] || e.g > g_[i]) continue;  // a stale entry
    closed_[i] = 1;
    ++expanded_;
    if (e.cell == target) return e.g;
    const Cell c = grid_.cell(e.cell);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Cell n{c.x + dx, c.y + dy};
        if (!grid_.passable(n)) continue;
        const bool diagonal = dx != 0 && dy != 0;
        if (diagonal && (!grid_.passable(c.x + dx, c.y) || !grid_.passable(c.x, c.y + dy)))
          continue;
        const double g = e.g + (diagonal ? kDiagonal : 1.0);
        const int next = grid_.index(n);
        if (visit(next, g)) open.push({g + octile(n, goal), g, next});
      }
    }
  }
  return -1.0;
}

}  // namespace mapfkc::generate
