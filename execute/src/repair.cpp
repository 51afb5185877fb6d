#include "mapfkc/execute/repair.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <set>

#include "mapfkc/execute/motion_profile.hpp"
#include "mapfkc/format/direction.hpp"
#include "mapfkc/format/motion.hpp"
#include "mapfkc/planner/free_space.hpp"

namespace mapfkc::execute {
namespace {

// How many of the nearest cells a cycle's agent tries as its place aside.
constexpr std::size_t kAsideCandidates = 64;
// How far (cells) from a goal a standing agent is checked for being walled in.
constexpr int kTrapReach = 8;

Point centre(Cell c) { return {static_cast<double>(c.x), static_cast<double>(c.y)}; }

class Repair {
 public:
  Repair(const RepairInput& input, std::vector<std::vector<State>>& states)
      : in_(input),
        states_(states),
        space_(*input.grid, input.model.radius_m),
        occupied_(static_cast<std::size_t>(input.tiling->count()), 0),
        parked_(occupied_.size(), 0),
        seen_(static_cast<std::size_t>(input.grid->width()) *
                  static_cast<std::size_t>(input.grid->height()),
              0),
        parent_(seen_.size(), -1) {
    const std::size_t n = states.size();
    at_.resize(n);
    rest_tiles_.resize(n);
    goal_tiles_.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
      const State& last = states[a].back();
      at_[a] = {static_cast<int>(std::lround(last.x)), static_cast<int>(std::lround(last.y))};
      input.tiling->covered(centre(at_[a]), centre(at_[a]), rest_tiles_[a]);
      input.tiling->covered(centre(input.goals[a]), centre(input.goals[a]), goal_tiles_[a]);
      occupy(a, 1);
      if (!input.stuck[a]) {
        for (int t : rest_tiles_[a]) ++parked_[static_cast<std::size_t>(t)];
      }
      clock_ = std::max(clock_, last.t);
    }
  }

  RepairResult run() {
    std::vector<std::size_t> left;
    for (std::size_t a = 0; a < states_.size(); ++a) {
      if (in_.stuck[a]) left.push_back(a);
    }
    while (!left.empty()) {
      bool moved = false;
      for (std::size_t i = 0; i < left.size();) {
        // A goal another disk rests on is out of reach this pass: seen from
        // the tiles, without a search (in a rotation that is every goal).
        std::vector<int> path;
        if (goal_free(left[i])) path = find_path(left[i], in_.goals[left[i]]);
        if (!path.empty() && walls_in(left[i], left)) path.clear();
        if (path.empty()) {
          ++i;
          continue;
        }
        drive(left[i], path);
        for (int t : goal_tiles_[left[i]]) ++parked_[static_cast<std::size_t>(t)];
        left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
        moved = true;
      }
      if (moved || left.empty()) continue;
      if (!step_aside(left)) break;
    }
    RepairResult result;
    result.repaired = std::move(repaired_);
    for (std::size_t a : left) result.unreachable_ids.push_back(in_.ids[a]);
    std::sort(result.unreachable_ids.begin(), result.unreachable_ids.end());
    return result;
  }

 private:
  void occupy(std::size_t a, int delta) {
    for (int t : rest_tiles_[a]) occupied_[static_cast<std::size_t>(t)] += delta;
  }

  void place(std::size_t a, Cell c) {
    occupy(a, -1);
    at_[a] = c;
    rest_tiles_[a].clear();
    in_.tiling->covered(centre(c), centre(c), rest_tiles_[a]);
    occupy(a, 1);
  }

  bool goal_free(std::size_t a) {
    occupy(a, -1);
    const bool free = std::all_of(goal_tiles_[a].begin(), goal_tiles_[a].end(), [this](int t) {
      return occupied_[static_cast<std::size_t>(t)] == 0;
    });
    occupy(a, 1);
    return free;
  }

  static bool meets(const std::vector<int>& x, const std::vector<int>& y) {
    for (int t : x) {
      if (std::binary_search(y.begin(), y.end(), t)) return true;
    }
    return false;
  }

  // Breadth-first over cells, moving between 4-neighbours with every tile
  // of the move free of the other disks at rest. Cells in the order
  // reached; `goal` >= 0 stops there.
  std::vector<int> reach(std::size_t a, int goal, bool parked_only = false) {
    const Grid& grid = *in_.grid;
    const std::vector<int>& occupied = parked_only ? parked_ : occupied_;
    occupy(a, -1);
    ++stamp_;
    std::vector<int> order;
    const int from = grid.index(at_[a]);
    seen_[static_cast<std::size_t>(from)] = stamp_;
    parent_[static_cast<std::size_t>(from)] = -1;
    std::deque<int> queue{from};
    std::vector<int> tiles;
    while (!queue.empty()) {
      const int u = queue.front();
      queue.pop_front();
      order.push_back(u);
      if (u == goal) break;
      const Cell cu = grid.cell(u);
      for (int d = 0; d < 4; ++d) {
        const Cell cv{cu.x + kGridDirections[d].dx, cu.y + kGridDirections[d].dy};
        if (!grid.passable(cv)) continue;
        const int v = grid.index(cv);
        if (seen_[static_cast<std::size_t>(v)] == stamp_) continue;
        if (!space_.rest_free(v) || !space_.move_free(u, d)) continue;
        tiles.clear();
        in_.tiling->covered(centre(cu), centre(cv), tiles);
        const bool clear = std::all_of(tiles.begin(), tiles.end(), [&occupied](int t) {
          return occupied[static_cast<std::size_t>(t)] == 0;
        });
        if (!clear) continue;
        seen_[static_cast<std::size_t>(v)] = stamp_;
        parent_[static_cast<std::size_t>(v)] = u;
        queue.push_back(v);
      }
    }
    occupy(a, 1);
    return order;
  }

  std::vector<int> path_to(int cell) const {
    std::vector<int> path;
    for (int c = cell; c >= 0; c = parent_[static_cast<std::size_t>(c)]) path.push_back(c);
    std::reverse(path.begin(), path.end());
    return path;
  }

  std::vector<int> find_path(std::size_t a, Cell goal, bool parked_only = false) {
    const int g = in_.grid->index(goal);
    const std::vector<int> order = reach(a, g, parked_only);
    // Already there (stuck at its goal on the way through): it stays.
    if (order.empty() || order.back() != g) return {};
    return path_to(g);
  }

  // Parking `a` at its goal would wall in a standing agent nearby: one that
  // could reach its goal past the parked disks alone (the standing ones
  // can still move) and no longer could. Only agents near that goal are
  // looked at, which keeps the repair fast on large fleets; a trap farther
  // away is not foreseen, and its agent is named if it cannot get home.
  bool walls_in(std::size_t a, const std::vector<std::size_t>& left) {
    const Cell g = in_.goals[a];
    auto near = [g](Cell c) { return std::abs(c.x - g.x) + std::abs(c.y - g.y) <= kTrapReach; };
    for (std::size_t b : left) {
      if (b == a || (!near(at_[b]) && !near(in_.goals[b]))) continue;
      if (find_path(b, in_.goals[b], true).empty()) continue;
      for (int t : goal_tiles_[a]) ++parked_[static_cast<std::size_t>(t)];
      const bool still = !find_path(b, in_.goals[b], true).empty();
      for (int t : goal_tiles_[a]) --parked_[static_cast<std::size_t>(t)];
      if (!still) return true;
    }
    return false;
  }

  // No stuck agent can reach its goal: every one stands where another
  // must go. Move one of them to the nearest cell from which an agent it
  // blocks can reach its goal, and not onto any stuck agent's goal.
  bool step_aside(const std::vector<std::size_t>& left) {
    for (std::size_t a : left) {
      std::vector<std::size_t> blocked;
      for (std::size_t b : left) {
        if (b != a && meets(goal_tiles_[b], rest_tiles_[a])) blocked.push_back(b);
      }
      if (blocked.empty()) continue;
      const std::vector<int> order = reach(a, -1);
      const Cell home = at_[a];
      std::size_t tried = 0;
      for (std::size_t i = 1; i < order.size() && tried < kAsideCandidates; ++i) {
        const Cell c = in_.grid->cell(order[i]);
        std::vector<int> tiles;
        in_.tiling->covered(centre(c), centre(c), tiles);
        const bool on_a_goal = std::any_of(
            left.begin(), left.end(), [&](std::size_t b) { return meets(goal_tiles_[b], tiles); });
        if (on_a_goal) continue;
        ++tried;
        place(a, c);
        const bool frees = std::any_of(blocked.begin(), blocked.end(), [&](std::size_t b) {
          return !find_path(b, in_.goals[b]).empty();
        });
        place(a, home);
        if (!frees) continue;
        // The way there, searched again (the checks above reused the search's memory).
        const std::vector<int> path = find_path(a, c);
        drive(a, path);
        return true;
      }
    }
    return false;
  }

  // Along the cells of `path` (path[0] where the agent stands), alone:
  // a turn in place, then the fastest rest-to-rest run, per straight run.
  void drive(std::size_t a, const std::vector<int>& path) {
    const Grid& grid = *in_.grid;
    std::vector<State>& out = states_[a];
    const Model& m = in_.model;
    if (!touched_.count(a)) {
      touched_.insert(a);
      repaired_.push_back({in_.ids[a], at_[a], clock_});
    }
    double heading = out.back().heading_deg;
    if (clock_ > out.back().t) out.push_back({clock_, out.back().x, out.back().y, heading, 0.0});
    std::size_t i = 0;
    while (i + 1 < path.size()) {
      const Cell from = grid.cell(path[i]);
      const Cell next = grid.cell(path[i + 1]);
      const int dx = next.x - from.x, dy = next.y - from.y;
      std::size_t j = i + 1;
      while (j + 1 < path.size()) {
        const Cell c = grid.cell(path[j]), d = grid.cell(path[j + 1]);
        if (d.x - c.x != dx || d.y - c.y != dy) break;
        ++j;
      }
      const double want = dx > 0 ? 0.0 : dy > 0 ? 90.0 : dx < 0 ? 180.0 : 270.0;
      const double angle = std::abs(turn_angle_deg(heading, want));
      if (angle > 0.0) {
        const double turn_s = m.turn_time_s * angle / 90.0;
        clock_ += turn_s > 0.0 ? std::max(turn_s, kMinPhaseS) : 0.0;
        heading = want;
        out.push_back(
            {clock_, static_cast<double>(from.x), static_cast<double>(from.y), heading, 0.0});
      }
      const double length = static_cast<double>(j - i);
      const Profile profile = stop_profile(clock_, 0.0, 0.0, length, m.v_max, *m.a_max, *m.d_max);
      for (int k = 0; k < profile.count; ++k) {
        const MotionPhase& p = profile.phases[static_cast<std::size_t>(k)];
        const bool last = k + 1 == profile.count;
        const double s = last ? length : p.s_end;
        out.push_back({p.t_end, from.x + s * dx, from.y + s * dy, heading, last ? 0.0 : p.v_end});
      }
      clock_ = profile.t_end();
      i = j;
    }
    place(a, grid.cell(path.back()));
  }

  const RepairInput& in_;
  std::vector<std::vector<State>>& states_;
  planner::FreeSpace space_;
  std::vector<int> occupied_;  // per tile: resting disks on it
  std::vector<int> parked_;    // per tile: disks at their goals for good
  std::vector<unsigned> seen_;
  std::vector<int> parent_;
  unsigned stamp_ = 0;
  std::vector<Cell> at_;
  std::vector<std::vector<int>> rest_tiles_, goal_tiles_;
  double clock_ = 0.0;
  std::vector<Repaired> repaired_;
  std::set<std::size_t> touched_;
};

}  // namespace

RepairResult repair_stuck(const RepairInput& input, std::vector<std::vector<State>>& states) {
  return Repair(input, states).run();
}

}  // namespace mapfkc::execute
