// Reference searches for the planner tests, written independently of the
// planner's search: an exhaustive reverse Dijkstra over the transition
// system without time (optimal cost-to-go on a static map), and a
// uniform-cost search over (cell, heading, speed level, time tick) with
// waits of one tick, against dynamic obstacles given as reserved intervals.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <queue>
#include <tuple>
#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/planner/direction.hpp"
#include "mapfkc/planner/free_space.hpp"
#include "mapfkc/planner/speed_transitions.hpp"

namespace mapfkc::test {

using planner::kDirX;
using planner::kDirY;

inline int state_index(const Grid& g, int cell, int dir, int level, int levels) {
  (void)g;
  return (cell * 4 + dir) * levels + level;
}

/// Least time from every (cell, heading, level) to rest at `goal` on the
/// static map: the exact optimum of the discretized single-agent problem.
inline std::vector<double> optimal_cost_to_go(const Grid& grid, const planner::FreeSpace& free,
                                              const planner::SpeedTransitions& table,
                                              double turn_time, Cell goal) {
  const int levels = table.level_count();
  const int n = grid.cell_count() * 4 * levels;
  // Forward edges, then Dijkstra on the reversed graph.
  std::vector<std::vector<std::pair<int, double>>> reverse(static_cast<std::size_t>(n));
  for (int cell = 0; cell < grid.cell_count(); ++cell) {
    if (!grid.passable(grid.cell(cell))) continue;
    const Cell c = grid.cell(cell);
    for (int dir = 0; dir < 4; ++dir) {
      for (int level = 0; level < levels; ++level) {
        const int from = state_index(grid, cell, dir, level, levels);
        for (int d = 0; d < 4; ++d) {
          if (level > 0 && d != dir) continue;  // moving: straight on only
          if (!free.move_free(cell, d)) continue;
          const double turn = level == 0 ? planner::quarter_turns(dir, d) * turn_time : 0.0;
          const int target = grid.index({c.x + kDirX[d], c.y + kDirY[d]});
          for (const planner::Transition& t : table.from(level)) {
            if (t.to == 0 && !free.rest_free(target)) continue;
            reverse[static_cast<std::size_t>(state_index(grid, target, d, t.to, levels))]
                .emplace_back(from, turn + t.duration_s);
          }
        }
      }
    }
  }
  std::vector<double> dist(static_cast<std::size_t>(n), INFINITY);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (int dir = 0; dir < 4; ++dir) {
    const int s = state_index(grid, grid.index(goal), dir, 0, levels);
    dist[static_cast<std::size_t>(s)] = 0.0;
    open.emplace(0.0, s);
  }
  while (!open.empty()) {
    const auto [d, s] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(s)]) continue;
    for (const auto& [from, cost] : reverse[static_cast<std::size_t>(s)]) {
      if (d + cost < dist[static_cast<std::size_t>(from)]) {
        dist[static_cast<std::size_t>(from)] = d + cost;
        open.emplace(d + cost, from);
      }
    }
  }
  return dist;
}

/// A reserved open interval (begin, end) of a cell, in ticks.
struct TickReservation {
  int cell;
  long begin, end;
};

/// Uniform-cost search over (cell, heading, level, tick) for an agent of
/// radius 0.5 (a move sweeps its two cells, a rest its cell): every
/// duration of the table and the turn time must be whole ticks. Waits are
/// one tick. Returns the least arrival time at rest at the goal (in ticks),
/// after which the goal is never reserved again; -1 if none within horizon.
inline long brute_force_arrival(const Grid& grid, const planner::SpeedTransitions& table,
                                double turn_time, double tick_s,
                                const std::vector<TickReservation>& reserved, Cell start,
                                int start_dir, Cell goal, long horizon) {
  auto ticks = [&](double seconds) {
    const double k = seconds / tick_s;
    const long r = std::lround(k);
    REQUIRE_MESSAGE(std::abs(k - r) < 1e-9, "duration " << seconds << " is not whole ticks");
    return r;
  };
  std::vector<std::vector<std::pair<long, long>>> by_cell(
      static_cast<std::size_t>(grid.cell_count()));
  for (const TickReservation& r : reserved)
    by_cell[static_cast<std::size_t>(r.cell)].emplace_back(r.begin, r.end);
  // The open interval (a, b) overlaps the open reservation, or a closed rest [a, b] does.
  auto swept_free = [&](int cell, long a, long b) {
    for (const auto& [rb, re] : by_cell[static_cast<std::size_t>(cell)]) {
      if (a < re && rb < b) return false;
    }
    return true;
  };
  auto free_forever = [&](int cell, long from) {
    for (const auto& [rb, re] : by_cell[static_cast<std::size_t>(cell)]) {
      if (re > from) return false;
    }
    return true;
  };
  const long turn = ticks(turn_time);
  const int levels = table.level_count();
  std::vector<bool> seen(static_cast<std::size_t>(grid.cell_count()) * 4 *
                         static_cast<std::size_t>(levels) * static_cast<std::size_t>(horizon + 1));
  auto seen_at = [&](int cell, int dir, int level, long t) {
    return seen[((static_cast<std::size_t>(cell) * 4 + static_cast<std::size_t>(dir)) *
                     static_cast<std::size_t>(levels) +
                 static_cast<std::size_t>(level)) *
                    static_cast<std::size_t>(horizon + 1) +
                static_cast<std::size_t>(t)];
  };
  using Entry = std::tuple<long, int, int, int>;  // tick, cell, dir, level
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const int s = grid.index(start);
  const int g = grid.index(goal);
  if (!swept_free(s, 0, 0)) return -1;
  open.emplace(0, s, start_dir, 0);
  while (!open.empty()) {
    const auto [t, cell, dir, level] = open.top();
    open.pop();
    if (t > horizon) break;
    if (seen_at(cell, dir, level, t)) continue;
    seen_at(cell, dir, level, t) = true;
    if (level == 0 && cell == g && free_forever(cell, t)) return t;
    const Cell c = grid.cell(cell);
    auto push = [&](int nc, int nd, int nl, long nt) {
      if (nt <= horizon && !seen_at(nc, nd, nl, nt)) open.emplace(nt, nc, nd, nl);
    };
    if (level == 0) {
      if (swept_free(cell, t, t + 1)) push(cell, dir, 0, t + 1);  // wait
      for (int nd : {(dir + 1) % 4, (dir + 3) % 4}) {
        if (swept_free(cell, t, t + turn)) push(cell, nd, 0, t + turn);
      }
    }
    const int nx = c.x + kDirX[dir];
    const int ny = c.y + kDirY[dir];
    if (!grid.passable(nx, ny)) continue;
    const int next = grid.index({nx, ny});
    for (const planner::Transition& tr : table.from(level)) {
      const long d = ticks(tr.duration_s);
      if (swept_free(cell, t, t + d) && swept_free(next, t, t + d)) push(next, dir, tr.to, t + d);
    }
  }
  return -1;
}

}  // namespace mapfkc::test
