#include "mapfkc/execute/source_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/direction.hpp"
#include "mapfkc/format/limits.hpp"
#include "text.hpp"

namespace mapfkc::execute {
namespace {

// Positions closer than this to a cell centre's line are on it (the
// validator's default tolerance).
constexpr double kTolerance = 1e-6;

std::string pointer(std::size_t agent) { return "/agents/" + std::to_string(agent); }
std::string pointer(std::size_t agent, std::size_t state) {
  return pointer(agent) + "/states/" + std::to_string(state);
}

bool near_integer(double v) { return std::abs(v - std::round(v)) <= kTolerance; }

// The law of the source's move from `from` to `to`; a move of no duration
// (which the validator reports) happens at once, at from.t.
MotionPiece source_law(const State& from, const State& to) {
  if (to.t > from.t) return segment_piece(from, to);
  MotionPiece at_once;
  at_once.t_begin = at_once.t_end = from.t;
  return at_once;
}

class PathReader {
 public:
  PathReader(const Plan& plan, std::size_t agent) : plan_(plan), agent_(agent) {}

  SourcePath read() {
    const std::vector<State>& states = plan_.agents[agent_].states;
    const State& first = states.front();
    for (std::size_t i = 0; i < states.size(); ++i) {
      check_values(states[i], i);
      if (i > 0 && states[i].t < states[i - 1].t)
        fail(i, "time runs backwards: " + message_number(states[i].t) + " s after " +
                    message_number(states[i - 1].t) + " s at state " + std::to_string(i - 1));
      check_on_map(states[i], i);
    }
    if (!near_integer(first.x) || !near_integer(first.y))
      fail(0, "the start " + point_text({first.x, first.y}) + " is not a cell centre");
    path_.start_t = first.t;
    path_.start_heading_deg = first.heading_deg;
    push_cell({static_cast<int>(std::round(first.x)), static_cast<int>(std::round(first.y))},
              first.t, 0);
    for (std::size_t i = 1; i < states.size(); ++i) step(states[i - 1], states[i], i);
    if (fraction_ > 0.0) fail(states.size() - 1, "the last state is between cell centres");
    const Point goal = plan_.agents[agent_].goal;
    const Cell last = path_.cells.back();
    path_.parked = states.size() == 1 && listed_without_path();
    if (!path_.parked &&
        (std::abs(goal.x - last.x) > kTolerance || std::abs(goal.y - last.y) > kTolerance))
      fail(states.size() - 1,
           "the last state " + cell_text(last) + " is not at the goal " + point_text(goal));
    path_.cost = path_.arrive_t.back();
    return std::move(path_);
  }

 private:
  /// Whether the source's planner says it has no path for this agent.
  bool listed_without_path() const {
    const Json& planner = plan_.planner;
    if (!planner.is_object() || !planner.contains("without_path")) return false;
    const Json& ids = planner["without_path"];
    if (!ids.is_array()) return false;
    const int id = plan_.agents[agent_].id;
    for (const Json& listed : ids)
      if (listed.is_number_integer() && listed.get<long long>() == id) return true;
    return false;
  }

  [[noreturn]] void fail(std::size_t state, const std::string& message) const {
    throw InputError("plan", pointer(agent_, state),
                     "agent " + std::to_string(plan_.agents[agent_].id) + ": " + message);
  }

  // The executor reads the source's timing as its order and its first
  // heading as the robot's: a value the format would refuse on reading
  // (plans built in memory, Python) is refused here too.
  void check_values(const State& s, std::size_t state) const {
    const double values[] = {s.t, s.x, s.y, s.heading_deg, s.v};
    const char* names[] = {"time", "x", "y", "heading", "speed"};
    for (std::size_t i = 0; i < 5; ++i) {
      if (!std::isfinite(values[i]) || std::abs(values[i]) > limits::kMaxStateMagnitude)
        fail(state, std::string("the ") + names[i] + " " + message_number(values[i]) +
                        " is not a number within the plan bound of 1e9");
    }
    if (!(s.heading_deg >= 0.0 && s.heading_deg < 360.0))
      fail(state, "the heading " + message_number(s.heading_deg) + " is outside [0, 360)");
    if (s.v < 0.0) fail(state, "the speed " + message_number(s.v) + " is negative");
  }

  // Before any cell arithmetic: a position far off the map would overflow
  // the cell coordinates or walk through billions of cells.
  void check_on_map(const State& s, std::size_t state) const {
    const Grid& grid = plan_.map.grid;
    const bool inside =
        s.x >= -0.5 && s.y >= -0.5 && s.x <= grid.width() - 0.5 && s.y <= grid.height() - 0.5;
    if (!inside) fail(state, "the state " + point_text({s.x, s.y}) + " is off the map");
  }

  void push_cell(Cell c, double t, std::size_t state) {
    if (!plan_.map.grid.passable(c))
      fail(state, "cell " + cell_text(c) + " is blocked or off the map");
    path_.cells.push_back(c);
    path_.arrive_t.push_back(t);
    path_.leave_t.push_back(t);
  }

  void step(const State& from, const State& to, std::size_t state) {
    const Cell base = path_.cells.back();
    const double px = base.x + (direction_ < 0 ? 0.0 : fraction_ * kGridDirections[direction_].dx);
    const double py = base.y + (direction_ < 0 ? 0.0 : fraction_ * kGridDirections[direction_].dy);
    const double dx = to.x - px;
    const double dy = to.y - py;
    const bool moves_x = std::abs(dx) > kTolerance;
    const bool moves_y = std::abs(dy) > kTolerance;
    if (!moves_x && !moves_y) {
      if (fraction_ == 0.0) path_.leave_t.back() = to.t;
      return;
    }
    if (moves_x && moves_y)
      fail(state, "moves diagonally from " + point_text({px, py}) + " to " +
                      point_text({to.x, to.y}) + " (moves must follow the grid)");
    const int dir = moves_x ? (dx > 0 ? 0 : 2) : (dy > 0 ? 1 : 3);
    if (fraction_ > 0.0 && dir != direction_)
      fail(state, "changes direction at " + point_text({px, py}) + ", between cell centres");
    direction_ = dir;
    const double length = std::abs(moves_x ? dx : dy);
    const double s_begin = static_cast<double>(path_.cells.size() - 1) + fraction_;
    const SourcePiece piece{s_begin, s_begin + length, source_law(from, to)};
    path_.pieces.push_back(piece);
    double reached = fraction_ + length;
    int whole = static_cast<int>(std::floor(reached + kTolerance));
    for (int m = 1; m <= whole; ++m) {
      const Cell next{base.x + m * kGridDirections[dir].dx, base.y + m * kGridDirections[dir].dy};
      const double t =
          m == whole && near_integer(reached) ? to.t : piece.law.time_at_arc(m - fraction_);
      push_cell(next, t, state);
    }
    fraction_ = near_integer(reached) ? 0.0 : reached - std::floor(reached);
    if (fraction_ == 0.0) direction_ = -1;
  }

  const Plan& plan_;
  std::size_t agent_;
  SourcePath path_;
  int direction_ = -1;     // of the move under way; -1 at a centre
  double fraction_ = 0.0;  // metres past the last cell's centre
};

}  // namespace

double SourcePath::time_at_arc(double s) const {
  // The piece that leaves arc s: at a centre where the source waits, the
  // time it moves on (a disk starts covering a tile just after that).
  auto it = std::upper_bound(pieces.begin(), pieces.end(), s + 1e-12,
                             [](double v, const SourcePiece& p) { return v < p.s_end; });
  if (it == pieces.end()) return pieces.empty() ? start_t : pieces.back().law.t_end;
  if (s <= it->s_begin) return it->law.t_begin;
  return it->law.time_at_arc(s - it->s_begin);
}

std::vector<SourcePath> read_source_paths(const Plan& plan) {
  std::vector<SourcePath> paths;
  paths.reserve(plan.agents.size());
  for (std::size_t i = 0; i < plan.agents.size(); ++i) {
    paths.push_back(PathReader(plan, i).read());
    if (paths.back().start_t != paths.front().start_t)
      throw InputError("plan", pointer(i, 0),
                       "agent " + std::to_string(plan.agents[i].id) + " starts at " +
                           message_number(paths.back().start_t) + " s, agent " +
                           std::to_string(plan.agents[0].id) + " at " +
                           message_number(paths.front().start_t) +
                           " s: the executor needs every agent to start at once");
  }
  return paths;
}

void check_source_collisions(const Plan& plan, const std::vector<SourcePath>& paths) {
  struct Stay {
    int cell;
    double t_begin, t_end;
    std::size_t agent;
    bool start, goal;
  };
  const Grid& grid = plan.map.grid;
  std::vector<Stay> stays;
  for (std::size_t a = 0; a < paths.size(); ++a) {
    const SourcePath& p = paths[a];
    for (std::size_t k = 0; k < p.cells.size(); ++k) {
      const bool goal = k + 1 == p.cells.size();
      stays.push_back({grid.index(p.cells[k]), p.arrive_t[k],
                       goal ? std::numeric_limits<double>::infinity() : p.leave_t[k], a, k == 0,
                       goal});
    }
  }
  std::sort(stays.begin(), stays.end(), [](const Stay& a, const Stay& b) {
    if (a.cell != b.cell) return a.cell < b.cell;
    if (a.t_begin != b.t_begin) return a.t_begin < b.t_begin;
    return a.agent < b.agent;
  });
  // Per cell, the earlier stay that lasts longest, and the longest of
  // another agent than its: a stay overlapping any earlier one of another
  // agent overlaps one of these two.
  std::size_t best = 0;
  std::size_t other = SIZE_MAX;
  for (std::size_t i = 0; i < stays.size(); ++i) {
    const Stay& b = stays[i];
    if (i == 0 || b.cell != stays[i - 1].cell) {
      best = i;
      other = SIZE_MAX;
      continue;
    }
    const std::size_t j = stays[best].agent != b.agent ? best : other;
    const bool overlaps = j != SIZE_MAX && b.t_begin <= stays[j].t_end;
    if (b.t_end > stays[best].t_end) {
      if (stays[best].agent != b.agent) other = best;
      best = i;
    } else if (b.agent != stays[best].agent &&
               (other == SIZE_MAX || b.t_end > stays[other].t_end)) {
      other = i;
    }
    if (!overlaps) continue;
    const Stay& a = stays[j];
    const int id_a = plan.agents[a.agent].id;
    const int id_b = plan.agents[b.agent].id;
    const std::string cell = cell_text(grid.cell(b.cell));
    std::string what;
    if (a.start && b.start) {
      what = "agents " + std::to_string(id_a) + " and " + std::to_string(id_b) +
             " start in the same cell " + cell;
    } else if (a.goal && b.goal) {
      what = "agents " + std::to_string(id_a) + " and " + std::to_string(id_b) +
             " end in the same cell " + cell;
    } else {
      what = "agents " + std::to_string(id_a) + " and " + std::to_string(id_b) +
             " are both at cell " + cell + " at source time " + message_number(b.t_begin) +
             " s: the source plan is in collision";
    }
    throw InputError("plan", pointer(b.agent), what);
  }
}

}  // namespace mapfkc::execute
