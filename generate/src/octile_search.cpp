#include "mapfkc/generate/octile_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <queue>

namespace mapfkc::generate {
namespace {

/// The sign of (a1 + b1·√2) − (a2 + b2·√2), exactly: lengths are counted
/// as straight and diagonal steps, so that equal lengths are equal (a sum
/// of doubles breaks the ties between the many equally short paths at
/// random, and A* then opens all of them).
int compare(OctileSearch::Length x, OctileSearch::Length y) {
  const long long da = static_cast<long long>(x.straight) - y.straight;
  const long long db = static_cast<long long>(x.diagonal) - y.diagonal;
  if (da >= 0 && db >= 0) return da > 0 || db > 0 ? 1 : 0;
  if (da <= 0 && db <= 0) return -1;
  // Opposite signs: compare da² with 2·db² (never equal, √2 is irrational).
  const bool straight_wins = da * da > 2 * db * db;
  return (da > 0) == straight_wins ? 1 : -1;
}

OctileSearch::Length octile(Cell a, Cell b) {
  const int dx = std::abs(a.x - b.x);
  const int dy = std::abs(a.y - b.y);
  return {std::abs(dx - dy), std::min(dx, dy)};
}

OctileSearch::Length plus(OctileSearch::Length a, OctileSearch::Length b) {
  return {a.straight + b.straight, a.diagonal + b.diagonal};
}

struct Entry {
  OctileSearch::Length f;  // g + the octile distance to the goal
  OctileSearch::Length g;
  int cell;
  // The queue's top is the smallest f; among equal f the largest g (the
  // one nearest the goal), then the smallest cell, so runs are repeatable.
  bool operator>(const Entry& o) const {
    if (const int c = compare(f, o.f); c != 0) return c > 0;
    if (const int c = compare(g, o.g); c != 0) return c < 0;
    return cell > o.cell;
  }
};

}  // namespace

double OctileSearch::Length::metres() const { return straight + diagonal * std::sqrt(2.0); }

OctileSearch::OctileSearch(const Grid& grid)
    : grid_(grid),
      g_(static_cast<std::size_t>(grid.cell_count())),
      seen_(static_cast<std::size_t>(grid.cell_count()), 0),
      closed_(static_cast<std::size_t>(grid.cell_count()), 0) {}

double OctileSearch::length(Cell start, Cell goal) {
  expanded_ = 0;
  if (!grid_.passable(start) || !grid_.passable(goal)) return -1.0;
  // A* must open every cell whose f is below the optimum. When a detour is
  // forced near one end (the goal in a pocket open only on the far side),
  // the search towards that end opens the whole parallelogram of cells
  // whose f is the octile distance, while the search from that end leaves
  // the pocket at once. So both directions are tried with a budget of
  // openings that grows fourfold, and the first to finish answers: the map
  // is undirected (a diagonal step needs the same two cells either way), so
  // both give the same exact length, and the cost is at most a few times
  // that of the cheaper direction.
  for (std::size_t budget = 1 << 12;; budget *= 4) {
    for (const bool forward : {true, false}) {
      const Outcome outcome = forward ? search(start, goal, budget) : search(goal, start, budget);
      if (outcome.status == Status::found) return outcome.length.metres();
      if (outcome.status == Status::unreachable) return -1.0;
    }
  }
}

OctileSearch::Outcome OctileSearch::search(Cell start, Cell goal, std::size_t budget) {
  if (++search_ == 0) {  // the stamps wrapped around: start them afresh
    std::fill(seen_.begin(), seen_.end(), 0);
    search_ = 1;
  }
  // Records `g` for `cell` when it is the first or a shorter way there.
  const auto improve = [&](int cell, Length g) {
    const auto i = static_cast<std::size_t>(cell);
    if (seen_[i] == search_ && (closed_[i] || compare(g_[i], g) <= 0)) return false;
    if (seen_[i] != search_) closed_[i] = 0;
    seen_[i] = search_;
    g_[i] = g;
    return true;
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  improve(grid_.index(start), {});
  open.push({octile(start, goal), {}, grid_.index(start)});
  const int target = grid_.index(goal);
  std::size_t opened = 0;
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    const auto i = static_cast<std::size_t>(e.cell);
    if (closed_[i] || compare(e.g, g_[i]) > 0) continue;  // a stale entry
    if (opened == budget) return {Status::over_budget, {}};
    closed_[i] = 1;
    ++opened;
    ++expanded_;
    if (e.cell == target) return {Status::found, e.g};
    const Cell c = grid_.cell(e.cell);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Cell n{c.x + dx, c.y + dy};
        if (!grid_.passable(n)) continue;
        const bool diagonal = dx != 0 && dy != 0;
        if (diagonal && (!grid_.passable(c.x + dx, c.y) || !grid_.passable(c.x, c.y + dy)))
          continue;
        const Length g = plus(e.g, diagonal ? Length{0, 1} : Length{1, 0});
        const int next = grid_.index(n);
        if (improve(next, g)) open.push({plus(g, octile(n, goal)), g, next});
      }
    }
  }
  return {Status::unreachable, {}};
}

}  // namespace mapfkc::generate
