#include "mapfkc/execute/executor.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <queue>
#include <string>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/random.hpp"
#include "mapfkc/execute/cell_order.hpp"
#include "mapfkc/execute/footprint.hpp"
#include "mapfkc/execute/motion_profile.hpp"
#include "mapfkc/execute/source_path.hpp"
#include "mapfkc/format/direction.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/motion.hpp"
#include "mapfkc/planner/free_space.hpp"
#include "mapfkc/planner/planner.hpp"
#include "passing_order.hpp"
#include "text.hpp"

namespace mapfkc::execute {
namespace {

// The longest random hold: times must stay within the plan bound of 1e9 s
// (limits.hpp), and a million seconds a stop is far past any study.
constexpr double kMaxHoldS = 1e6;

// Pieces shorter than this are not written: the validator derives
// accelerations from time differences, and a microsecond keeps them exact
// to its tolerance at times of thousands of seconds. Likewise no moving
// piece shorter than kMinArc (m): the validator takes a displacement below
// its tolerance for a wait.
constexpr double kMinPiece = kMinPhaseS;
constexpr double kMinArc = kMinPhaseArc;

int direction(Cell from, Cell to) {
  for (int d = 0; d < 4; ++d) {
    if (from.x + kGridDirections[d].dx == to.x && from.y + kGridDirections[d].dy == to.y) return d;
  }
  return -1;
}

// The planner's model limits (planner.hpp, ModelLimits): inside them the
// written times and positions carry every phase to the validator's
// tolerance; far outside (a_max 1e5: a ramp of 2e-5 s) they do not.
void check_model(const Model& m) {
  auto bad = [](const char* field, const std::string& why) {
    throw InputError("model", std::string("/model/") + field, why);
  };
  auto range = [&](const char* field, const char* flag, double value, double lo, double hi) {
    if (!(value >= lo && value <= hi))
      bad(field, std::string("must be in [") + message_number(lo) + ", " + message_number(hi) +
                     "], found " + message_number(value) + " (" + flag + ")");
  };
  const planner::ModelLimits limits;
  if (!(m.radius_m > 0.0) || !(m.radius_m <= limits.radius_max_m))
    bad("radius", "must be in (0, " + message_number(limits.radius_max_m) + "] m, found " +
                      message_number(m.radius_m) + " (--radius)");
  range("v_max", "--v-max", m.v_max, limits.speed_min, limits.speed_max);
  if (!m.a_max) bad("a_max", "the executing robot needs a finite positive acceleration (--a-max)");
  if (!m.d_max) bad("d_max", "the executing robot needs a finite positive deceleration (--d-max)");
  range("a_max", "--a-max", *m.a_max, limits.acceleration_min, limits.acceleration_max);
  range("d_max", "--d-max", *m.d_max, limits.acceleration_min, limits.acceleration_max);
  range("turn_time", "--turn-time", m.turn_time_s, 0.0, limits.turn_time_max_s);
  // A rest-to-rest move of one cell must ramp up and down over phase_min
  // (m and s) each, as the planner asks.
  const Profile one = stop_profile(0.0, 0.0, 0.0, 1.0, m.v_max, *m.a_max, *m.d_max);
  for (const MotionPhase& p :
       {one.phases[0], one.phases[static_cast<std::size_t>(one.count - 1)]}) {
    if (p.s_end - p.s_begin < limits.phase_min || p.t_end - p.t_begin < limits.phase_min)
      bad("a_max", "with a_max " + message_number(*m.a_max) + ", d_max " +
                       message_number(*m.d_max) + " and v_max " + message_number(m.v_max) +
                       " a one-cell move ramps over " + message_number(p.s_end - p.s_begin) +
                       " m in " + message_number(p.t_end - p.t_begin) + " s, less than " +
                       message_number(limits.phase_min) + " (limits too far apart)");
  }
}

// Every rest and move of every path must keep the disk clear of blocked
// cells and inside the map, as the planner's free space sees it.
void check_fit(const Plan& plan, const std::vector<SourcePath>& paths, double radius) {
  const Grid& grid = plan.map.grid;
  const planner::FreeSpace space(grid, radius);
  for (std::size_t a = 0; a < paths.size(); ++a) {
    const std::vector<Cell>& cells = paths[a].cells;
    const std::string agent = "agent " + std::to_string(plan.agents[a].id) + ": ";
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (!space.rest_free(grid.index(cells[k])))
        throw InputError("plan", "/agents/" + std::to_string(a),
                         agent + "a disk of radius " + message_number(radius) +
                             " m does not fit at cell " + cell_text(cells[k]));
      if (k == 0) continue;
      if (!space.move_free(grid.index(cells[k - 1]), direction(cells[k - 1], cells[k])))
        throw InputError("plan", "/agents/" + std::to_string(a),
                         agent + "a disk of radius " + message_number(radius) +
                             " m cannot pass from " + cell_text(cells[k - 1]) + " to " +
                             cell_text(cells[k]));
    }
  }
}

// Disks that overlap at the start or at their goals are in collision before
// the order can do anything about it (adjacent starts at r > 0.5, diagonal
// ones at r > sqrt(2) / 2). Two disks touching is no collision.
void check_rest_clearance(const Plan& plan, const std::vector<SourcePath>& paths, double radius,
                          bool at_goal) {
  const Grid& grid = plan.map.grid;
  std::vector<int> agent_at(
      static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height()), -1);
  auto cell_of = [&](std::size_t a) {
    return at_goal ? paths[a].cells.back() : paths[a].cells.front();
  };
  for (std::size_t a = 0; a < paths.size(); ++a)
    agent_at[static_cast<std::size_t>(grid.index(cell_of(a)))] = static_cast<int>(a);
  const int reach = static_cast<int>(std::ceil(2.0 * radius));
  const double limit = 4.0 * radius * radius * (1.0 - 1e-12);
  for (std::size_t a = 0; a < paths.size(); ++a) {
    const Cell c = cell_of(a);
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !grid.in_bounds(n) || dx * dx + dy * dy >= limit) continue;
        const int b = agent_at[static_cast<std::size_t>(grid.index(n))];
        if (b < 0 || static_cast<std::size_t>(b) > a) continue;
        const std::string first = std::to_string(plan.agents[static_cast<std::size_t>(b)].id);
        throw InputError("plan", "/agents/" + std::to_string(a),
                         "agents " + first + " and " + std::to_string(plan.agents[a].id) +
                             (at_goal ? " end at " : " start at ") +
                             cell_text(cell_of(static_cast<std::size_t>(b))) + " and " +
                             cell_text(c) + ", " + message_number(std::sqrt(dx * dx + dy * dy)) +
                             " m apart: disks of radius " + message_number(radius) +
                             " m overlap there (the source is in collision " +
                             (at_goal ? "at its end)" : "at its start)"));
      }
    }
  }
}

double uniform01(SplitMix64& rng) { return static_cast<double>(rng.next() >> 11) * 0x1p-53; }

struct Event {
  double t;
  int agent;
  std::uint64_t version;
  friend bool operator>(const Event& a, const Event& b) {
    if (a.t != b.t) return a.t > b.t;
    if (a.agent != b.agent) return a.agent > b.agent;
    return a.version > b.version;
  }
};

enum class Mode { rest, turning, holding, moving, done };

struct Runner {
  std::vector<int> dir;        // per move k = 1..n at [k - 1]
  std::vector<double> hold_s;  // per cell: random hold
  std::vector<int> next_stop;  // per cell k: the first m > k where the agent must stop
  int n = 0;
  int released = 0;  // moves 1..released may start
  Mode mode = Mode::rest;
  int cell = 0;  // at rest: the cell; moving: where the run began
  double heading_deg = 0;
  double until = 0;  // end of a turn or a hold
  double turn_to_deg = 0;
  bool waiting = false;
  double waiting_since = 0;
  int served_hold = -1;  // the cell whose hold is done
  Profile profile;
  int target = 0;
  int written = 0;  // phases of the profile already written
  std::size_t next_exit = 0;
  std::uint64_t version = 0;
  std::vector<State> states;
  double cost = 0;
  double held_s = 0;
};

// What both orders' runs share: the source read and checked, and its order.
struct Prepared {
  std::vector<SourcePath> paths;
  std::unique_ptr<Tiling> tiling;
  std::unique_ptr<CellOrder> order;
  std::vector<int> ids;  // per agent
  std::vector<Deadlock> deadlocks;
};

Prepared prepare(const Plan& source, const ExecuteOptions& options) {
  check_model(options.model);
  if (!(options.delays.probability >= 0.0 && options.delays.probability <= 1.0) ||
      !(options.delays.max_s >= 0.0 && options.delays.max_s <= kMaxHoldS))
    throw InputError(
        "--delay", "",
        "expected a probability in [0, 1] and seconds in [0, " + message_number(kMaxHoldS) + "]");
  Prepared p;
  p.paths = read_source_paths(source);
  check_source_collisions(source, p.paths);
  check_fit(source, p.paths, options.model.radius_m);
  check_rest_clearance(source, p.paths, options.model.radius_m, false);
  check_rest_clearance(source, p.paths, options.model.radius_m, true);
  p.tiling = std::make_unique<Tiling>(source.map.grid, options.model.radius_m);
  p.order = std::make_unique<CellOrder>(p.paths, *p.tiling);
  for (const PlanAgent& agent : source.agents) p.ids.push_back(agent.id);
  p.deadlocks = p.order->deadlocks(p.ids, *p.tiling);
  return p;
}

class Execution {
 public:
  Execution(const Plan& source, const ExecuteOptions& options, const Prepared& prepared,
            bool switching)
      : source_(source),
        options_(options),
        switching_(switching),
        paths_(prepared.paths),
        tiling_(prepared.tiling.get()),
        order_(prepared.order.get()),
        ids_(prepared.ids),
        deadlocks_(prepared.deadlocks) {}

  ExecuteResult run();

 private:
  void prepare_runners();
  void decide(int a, double t);
  void start_moving(int a, double t);
  void on_event(int a, double t);
  void release(std::size_t visit, double t);
  void unwait(int move, double t);
  void try_switch(int a, double t);
  void on_release(int a, double t);
  const std::vector<std::size_t>& exits_of(int a) const {
    return passing_ ? all_exits_[static_cast<std::size_t>(a)] : order_->exits_of(a);
  }
  void schedule(int a);
  void repair(const std::vector<int>& ids, ExecuteResult& result);
  void write_phases_until(Runner& r, double t);
  void push_state(Runner& r, double t, double s, double v);
  Point position(const Runner& r, double s) const;

  const Plan& source_;
  const ExecuteOptions& options_;
  bool switching_ = false;
  std::unique_ptr<PassingOrder> passing_;            // with switching, when the order is acyclic
  std::vector<std::vector<std::size_t>> all_exits_;  // per agent: every exit, by arc
  std::vector<std::pair<std::size_t, std::size_t>> candidates_;
  const std::vector<SourcePath>& paths_;
  const Tiling* tiling_;
  const CellOrder* order_;
  const std::vector<int>& ids_;
  const std::vector<Deadlock>& deadlocks_;
  std::vector<int> waits_;
  std::vector<Runner> runners_;
  std::priority_queue<Event, std::vector<Event>, std::greater<>> queue_;
  double now_ = 0;
  ExecuteStats stats_;
};

Point Execution::position(const Runner& r, double s) const {
  const std::vector<Cell>& cells = paths_[static_cast<std::size_t>(&r - runners_.data())].cells;
  const Cell base = cells[static_cast<std::size_t>(r.cell)];
  if (r.mode != Mode::moving) return {static_cast<double>(base.x), static_cast<double>(base.y)};
  const int d = r.dir[static_cast<std::size_t>(r.cell)];
  const double along = s - r.cell;
  const double rounded = std::round(along);
  const double exact = std::abs(along - rounded) < 1e-12 ? rounded : along;
  return {base.x + exact * kGridDirections[d].dx, base.y + exact * kGridDirections[d].dy};
}

void Execution::push_state(Runner& r, double t, double s, double v) {
  const Point p = position(r, s);
  State state{t, p.x, p.y, r.heading_deg, v};
  if (!r.states.empty()) {
    const State& last = r.states.back();
    if (last == state) return;
    // An event a rounding after the state written last (the queue never
    // goes back in time, so an event computed an ulp early runs at now;
    // a phase's end and a re-plan's cut computed apart) would write a
    // piece of 1e-13 s: that state is already written, and an instant
    // turn (turn_time 0) takes no time at all.
    if (t - last.t < kMinPiece && std::abs(last.x - p.x) + std::abs(last.y - p.y) < 1e-9 &&
        std::abs(last.v - v) < 1e-9) {
      if (last.heading_deg == r.heading_deg) return;
      state.t = last.t;
    }
  }
  r.states.push_back(state);
}

void Execution::prepare_runners() {
  const bool delays = options_.delays.probability > 0.0 && options_.delays.max_s > 0.0;
  SplitMix64 rng(options_.delays.seed);
  runners_.resize(paths_.size());
  for (std::size_t a = 0; a < paths_.size(); ++a) {
    const SourcePath& p = paths_[a];
    Runner& r = runners_[a];
    r.n = p.moves();
    r.heading_deg = p.start_heading_deg;
    for (int k = 1; k <= r.n; ++k)
      r.dir.push_back(direction(p.cells[static_cast<std::size_t>(k - 1)],
                                p.cells[static_cast<std::size_t>(k)]));
    r.hold_s.assign(static_cast<std::size_t>(r.n + 1), 0.0);
    if (delays) {
      for (int k = 0; k < r.n; ++k) {
        if (uniform01(rng) < options_.delays.probability) {
          // A hold too short to write is no hold (the draw is kept, so
          // the other holds of the seed stay the same).
          const double hold = uniform01(rng) * options_.delays.max_s;
          r.hold_s[static_cast<std::size_t>(k)] = hold >= kMinPiece ? hold : 0.0;
        }
      }
    }
    r.next_stop.assign(static_cast<std::size_t>(r.n + 1), r.n);
    for (int k = r.n - 1; k >= 0; --k) {
      const int m = k + 1;
      const bool stops =
          m == r.n || r.hold_s[static_cast<std::size_t>(m)] > 0.0 ||
          r.dir[static_cast<std::size_t>(m - 1)] != r.dir[static_cast<std::size_t>(m)];
      r.next_stop[static_cast<std::size_t>(k)] =
          stops ? m : r.next_stop[static_cast<std::size_t>(m)];
    }
    while (r.released < r.n &&
           waits_[static_cast<std::size_t>(order_->move_id(static_cast<int>(a), r.released + 1))] ==
               0)
      ++r.released;
    r.states.push_back({p.start_t, static_cast<double>(p.cells[0].x),
                        static_cast<double>(p.cells[0].y), r.heading_deg, 0.0});
  }
}

// At rest at r.cell: finish, hold, turn, move on or wait.
void Execution::decide(int a, double t) {
  Runner& r = runners_[static_cast<std::size_t>(a)];
  r.mode = Mode::rest;
  if (r.cell == r.n) {
    r.mode = Mode::done;
    r.cost = t;
    return;
  }
  const double hold = r.hold_s[static_cast<std::size_t>(r.cell)];
  if (hold > 0.0 && r.served_hold != r.cell) {
    r.served_hold = r.cell;
    r.mode = Mode::holding;
    r.until = t + hold;
    ++stats_.delays;
    stats_.delay_s += hold;
    push_state(r, t, r.cell, 0.0);
    schedule(a);
    return;
  }
  const double want = 90.0 * r.dir[static_cast<std::size_t>(r.cell)];
  const double angle = std::abs(turn_angle_deg(r.heading_deg, want));
  if (angle > 0.0) {
    push_state(r, t, r.cell, 0.0);
    r.mode = Mode::turning;
    r.turn_to_deg = want;
    // A turn takes its time, or none at all (turn_time 0: an instant turn,
    // which the format allows); never a sliver of a microsecond.
    const double turn_s = options_.model.turn_time_s * angle / 90.0;
    r.until = t + (turn_s > 0.0 ? std::max(turn_s, kMinPiece) : 0.0);
    schedule(a);
    return;
  }
  if (r.released > r.cell) {
    start_moving(a, t);
  } else {
    push_state(r, t, r.cell, 0.0);
    r.waiting = true;
    r.waiting_since = t;
    if (passing_) try_switch(a, t);
  }
}

void Execution::start_moving(int a, double t) {
  Runner& r = runners_[static_cast<std::size_t>(a)];
  push_state(r, t, r.cell, 0.0);
  r.mode = Mode::moving;
  r.target = std::min(r.next_stop[static_cast<std::size_t>(r.cell)], r.released);
  const Model& m = options_.model;
  r.profile = stop_profile(t, r.cell, 0.0, r.target, m.v_max, *m.a_max, *m.d_max);
  r.written = 0;
  if (passing_) {
    passing_->commit(a, r.target);
    schedule(a);
    try_switch(a, t);
    return;
  }
  schedule(a);
}

void Execution::schedule(int a) {
  Runner& r = runners_[static_cast<std::size_t>(a)];
  ++r.version;
  double t = 0;
  if (r.mode == Mode::turning || r.mode == Mode::holding) {
    t = r.until;
  } else if (r.mode == Mode::moving) {
    t = r.profile.t_end();
    const std::vector<std::size_t>& exits = exits_of(a);
    if (r.next_exit < exits.size()) {
      const double arc = order_->visits()[exits[r.next_exit]].exit_arc;
      if (arc <= r.target) t = std::min(t, r.profile.time_at_arc(arc));
    }
  } else {
    return;
  }
  queue_.push({std::max(t, now_), a, r.version});
}

void Execution::write_phases_until(Runner& r, double t) {
  while (r.written < r.profile.count) {
    const MotionPhase& p = r.profile.phases[static_cast<std::size_t>(r.written)];
    if (p.t_end > t) break;
    push_state(r, p.t_end, p.s_end, p.v_end);
    ++r.written;
  }
}

void Execution::on_event(int a, double t) {
  Runner& r = runners_[static_cast<std::size_t>(a)];
  if (r.mode == Mode::turning) {
    r.heading_deg = r.turn_to_deg;
    push_state(r, t, r.cell, 0.0);
    decide(a, t);
    return;
  }
  if (r.mode == Mode::holding) {
    push_state(r, t, r.cell, 0.0);
    decide(a, t);
    return;
  }
  if (r.mode != Mode::moving) return;
  const std::vector<std::size_t>& exits = exits_of(a);
  while (r.next_exit < exits.size()) {
    const double arc = order_->visits()[exits[r.next_exit]].exit_arc;
    if (arc > r.target || r.profile.time_at_arc(arc) > t) break;
    ++r.next_exit;
    release(exits[r.next_exit - 1], t);
  }
  if (t >= r.profile.t_end()) {
    write_phases_until(r, r.profile.t_end());
    r.cell = r.target;
    r.mode = Mode::rest;
    decide(a, t);
  } else {
    schedule(a);
  }
}

void Execution::release(std::size_t visit, double t) {
  if (!passing_) {
    for (int move : order_->released_by(visit)) unwait(move, t);
    return;
  }
  const std::size_t freed = passing_->leave(visit);
  if (order_->visits()[visit].first_move == 0) {
    for (int move : order_->released_by(visit)) unwait(move, t);
  } else if (freed != PassingOrder::kNone) {
    unwait(order_->gate_of(freed), t);
  }
  // The tile may now be free for the one waiting behind its next visitor.
  const std::size_t i = passing_->next(visit);
  if (i == PassingOrder::kNone || passing_->entered(i)) return;
  const std::size_t w = passing_->next(i);
  if (w != PassingOrder::kNone) try_switch(order_->visits()[w].agent, t);
}

void Execution::unwait(int move, double t) {
  if (--waits_[static_cast<std::size_t>(move)] != 0) {
    // Still waiting: another of its tiles may be one to trade.
    if (passing_) try_switch(order_->agent_of_move(move), t);
    return;
  }
  const int b = order_->agent_of_move(move);
  Runner& r = runners_[static_cast<std::size_t>(b)];
  const int before = r.released;
  while (r.released < r.n &&
         waits_[static_cast<std::size_t>(order_->move_id(b, r.released + 1))] == 0)
    ++r.released;
  if (r.released > before) on_release(b, t);
}

// Agent a stands waiting for its next move: where every visit that move
// waits for has not started towards the tile (and the tile is free), the
// two trade places, if that leaves the order acyclic (passing_order.hpp).
void Execution::try_switch(int a, double t) {
  Runner& r = runners_[static_cast<std::size_t>(a)];
  // Standing at the gate, or on the way to stop before it.
  const bool standing = r.mode == Mode::rest && r.waiting;
  const bool stopping = r.mode == Mode::moving && r.target == r.released;
  if (!(standing || stopping) || r.released >= r.n) return;
  const int gate = order_->move_id(a, r.released + 1);
  const int need = waits_[static_cast<std::size_t>(gate)];
  if (need == 0) return;
  // When it will stand there; an earlier visitor goes on first unless even
  // at full speed from where it is now it would come later.
  const double arrive = standing ? t : r.profile.t_end();
  // Every visit the gate waits for must be one to pass, else it waits anyway.
  candidates_.clear();
  for (const std::size_t* w = passing_->entering_begin(gate); w != passing_->entering_end(gate);
       ++w) {
    if (passing_->pending(*w)) candidates_.emplace_back(0, *w);
  }
  if (static_cast<int>(candidates_.size()) != need) return;
  const std::vector<std::pair<std::size_t, std::size_t>> visits = candidates_;
  for (const auto& entry : visits) {
    const std::size_t w = entry.second;
    // Past every earlier visitor of the tile that has not set off, nearest first.
    while (passing_->pending(w)) {
      const std::size_t i = passing_->prev(w);
      const Visit& vi = order_->visits()[i];
      if (passing_->entered(i) || !passing_->tile_free(vi.tile) ||
          passing_->committed(vi.agent) >= vi.first_move)
        return;
      const Runner& other = runners_[static_cast<std::size_t>(vi.agent)];
      double from = other.cell;
      double ready = t;
      if (other.mode == Mode::moving) {
        from = other.profile.at(t).arc_at(t);
      } else if (other.mode == Mode::turning || other.mode == Mode::holding) {
        ready = other.until;
      }
      const double soonest =
          ready + std::max(0.0, (vi.first_move - 1) - from) / options_.model.v_max;
      if (soonest < arrive) return;
      PassingOrder::Reversal rv;
      if (!passing_->reverse(i, w, rv)) return;
      ++stats_.reversals;
      auto hold = [this](int move, int by) {
        waits_[static_cast<std::size_t>(move)] += by;
        const int b = order_->agent_of_move(move);
        Runner& x = runners_[static_cast<std::size_t>(b)];
        x.released = std::min(x.released, move - order_->move_id(b, 1));
      };
      if (rv.held) hold(rv.held_move, rv.held);
      if (rv.shift > 0) hold(rv.shifted_move, rv.shift);
      if (rv.shift < 0) unwait(rv.shifted_move, t);
      if (rv.freed) unwait(rv.freed_move, t);
    }
  }
}

void Execution::on_release(int a, double t) {
  Runner& r = runners_[static_cast<std::size_t>(a)];
  if (r.mode == Mode::rest && r.waiting) {
    r.waiting = false;
    const double held = t - r.waiting_since;
    if (held > 0.0) {
      ++stats_.holds;
      stats_.hold_s += held;
      r.held_s += held;
    }
    start_moving(a, t);
    return;
  }
  if (r.mode != Mode::moving) return;
  const int target = std::min(r.next_stop[static_cast<std::size_t>(r.cell)], r.released);
  if (target <= r.target) return;
  // Re-plan from the state at t, or a little later on the old (safe)
  // motion so that no written piece is shorter than kMinPiece or kMinArc.
  const MotionPhase& p = r.profile.at(t);
  double cut = t;
  if (p.arc_at(cut) - p.s_begin < kMinArc || cut - p.t_begin < kMinPiece)
    cut = std::max(p.time_at(std::min(p.s_end, p.s_begin + kMinArc)), p.t_begin + kMinPiece);
  if (p.s_end - p.arc_at(cut) < kMinArc || p.t_end - cut < kMinPiece) cut = p.t_end;
  cut = std::min(cut, p.t_end);
  write_phases_until(r, cut);
  const MotionPhase& q = r.profile.at(cut);
  const double s = cut >= r.profile.t_end() ? r.profile.s_end() : q.arc_at(cut);
  const double v = cut >= r.profile.t_end() ? 0.0 : q.speed_at(cut);
  push_state(r, cut, s, v);
  r.target = target;
  const Model& m = options_.model;
  r.profile = stop_profile(cut, s, v, r.target, m.v_max, *m.a_max, *m.d_max);
  r.written = 0;
  if (passing_) {
    passing_->commit(a, r.target);
    schedule(a);
    try_switch(a, t);
    return;
  }
  schedule(a);
}

// The agents left standing, planned together and driven like any source
// once every other agent has parked: the planner at a fixed speed, from
// where they stand, in the map with every parked agent's cell blocked, and
// its plan executed with the robot's limits. Those the planner cannot
// solve stay where they stand (their cells blocked too, the others planned
// again) and are left in `stuck` for the one-at-a-time repair (repair.hpp)
// that follows. Only for disks within their cell (r <= 0.5), where a
// standing disk is its cell. Returns whether any agent was brought home.
bool replan_stuck(const Plan& source, const ExecuteOptions& options, const std::vector<int>& ids,
                  std::vector<bool>& stuck, const std::vector<Cell>& goals,
                  std::vector<std::vector<State>>& states, std::vector<Repaired>& repaired) {
  constexpr int kRounds = 4;
  if (options.model.radius_m > 0.5) return false;
  double latest = 0.0;
  for (const std::vector<State>& s : states) latest = std::max(latest, s.back().t);
  // A little after the last state, so no agent's wait until then is a sliver.
  const double t0 = latest + 10.0 * kMinPiece;
  std::vector<Cell> at(states.size());
  std::vector<bool> plan_it(states.size(), false);
  for (std::size_t a = 0; a < states.size(); ++a) {
    const State& last = states[a].back();
    at[a] = {static_cast<int>(std::lround(last.x)), static_cast<int>(std::lround(last.y))};
    if (std::abs(last.x - at[a].x) > 1e-9 || std::abs(last.y - at[a].y) > 1e-9) return false;
    const double quarter = std::round(last.heading_deg / 90.0);
    plan_it[a] = stuck[a] && std::abs(last.heading_deg - 90.0 * quarter) <= 1e-9;
  }
  for (int round = 0; round < kRounds; ++round) {
    std::vector<std::string> rows = source.map.grid.rows();
    Instance sub;
    sub.model = options.model;
    std::vector<std::size_t> members;
    for (std::size_t a = 0; a < states.size(); ++a) {
      if (!plan_it[a]) {
        rows[static_cast<std::size_t>(at[a].y)][static_cast<std::size_t>(at[a].x)] = '@';
        continue;
      }
      InstanceAgent agent;
      agent.id = ids[a];
      agent.start = at[a];
      const int quarter = static_cast<int>(std::lround(states[a].back().heading_deg / 90.0));
      agent.heading_deg = ((quarter % 4 + 4) % 4) * 90;
      agent.goal = goals[a];
      sub.agents.push_back(agent);
      members.push_back(a);
    }
    if (members.empty()) return false;
    sub.map = source.map;
    sub.map.grid = Grid(rows);
    planner::PlanResult planned;
    try {
      planner::PlannerOptions po;
      po.fixed_speed = options.model.v_max;
      planned = planner::plan_instance(sub, po);
    } catch (const InputError&) {
      return false;
    }
    if (!planned.unsolved_ids.empty()) {
      // Those stay where they stand; the others are planned again around them.
      for (std::size_t a : members) {
        if (std::find(planned.unsolved_ids.begin(), planned.unsolved_ids.end(), ids[a]) !=
            planned.unsolved_ids.end())
          plan_it[a] = false;
      }
      continue;
    }
    ExecuteResult driven;
    try {
      ExecuteOptions drive;
      drive.model = options.model;
      drive.passing = Passing::fixed;
      driven = execute_plan(planned.plan, drive);
    } catch (const InputError&) {
      return false;
    }
    if (!driven.complete || driven.plan.agents.size() != members.size()) return false;
    for (std::size_t k = 0; k < members.size(); ++k) {
      if (driven.plan.agents[k].id != ids[members[k]]) return false;
    }
    for (std::size_t k = 0; k < members.size(); ++k) {
      const std::size_t a = members[k];
      for (State s : driven.plan.agents[k].states) {
        s.t += t0;
        states[a].push_back(s);
      }
      repaired.push_back({ids[a], at[a], t0});
      stuck[a] = false;
    }
    return true;
  }
  return false;
}

// The agents left standing planned together (replan_stuck), else moved home
// one at a time once the others have parked (repair.hpp); those that arrive
// count as done at their arrival.
void Execution::repair(const std::vector<int>& ids, ExecuteResult& result) {
  RepairInput in;
  in.grid = &source_.map.grid;
  in.tiling = tiling_;
  in.model = options_.model;
  in.ids = ids;
  bool any = false;
  std::vector<std::vector<State>> states(runners_.size());
  for (std::size_t a = 0; a < runners_.size(); ++a) {
    in.goals.push_back(paths_[a].cells.back());
    in.stuck.push_back(runners_[a].mode != Mode::done);
    any = any || in.stuck.back();
    states[a] = std::move(runners_[a].states);
  }
  if (any && replan_stuck(source_, options_, ids, in.stuck, in.goals, states, result.repaired))
    any = std::find(in.stuck.begin(), in.stuck.end(), true) != in.stuck.end();
  if (any) {
    RepairResult repaired = repair_stuck(in, states);
    result.repaired.insert(result.repaired.end(), repaired.repaired.begin(),
                           repaired.repaired.end());
    result.repaired_unreachable = std::move(repaired.unreachable_ids);
  }
  for (std::size_t a = 0; a < runners_.size(); ++a) {
    Runner& r = runners_[a];
    r.states = std::move(states[a]);
    const bool unreachable =
        std::find(result.repaired_unreachable.begin(), result.repaired_unreachable.end(), ids[a]) !=
        result.repaired_unreachable.end();
    if (r.mode != Mode::done && !unreachable) {
      r.mode = Mode::done;
      r.cost = r.states.back().t;
    }
  }
}

ExecuteResult Execution::run() {
  const std::vector<int>& ids = ids_;
  ExecuteResult result;
  result.deadlocks = deadlocks_;
  waits_.resize(order_->move_count());
  for (std::size_t m = 0; m < waits_.size(); ++m) waits_[m] = order_->waits_of(static_cast<int>(m));
  if (switching_ && result.deadlocks.empty()) {
    passing_ = std::make_unique<PassingOrder>(*order_, paths_);
    if (!passing_->usable()) passing_.reset();
  }
  if (passing_) {
    // Every exit counts: a reversal may make any visit release another.
    const std::vector<Visit>& visits = order_->visits();
    all_exits_.resize(paths_.size());
    for (std::size_t v = 0; v < visits.size(); ++v) {
      if (visits[v].last_move != kParked)
        all_exits_[static_cast<std::size_t>(visits[v].agent)].push_back(v);
    }
    for (auto& list : all_exits_) {
      std::stable_sort(list.begin(), list.end(), [&visits](std::size_t x, std::size_t y) {
        return visits[x].exit_arc < visits[y].exit_arc;
      });
    }
    stats_.passing = Passing::switched;
  }
  prepare_runners();
  if (!paths_.empty()) now_ = paths_.front().start_t;
  for (std::size_t a = 0; a < runners_.size(); ++a) decide(static_cast<int>(a), now_);
  while (!queue_.empty()) {
    const Event e = queue_.top();
    queue_.pop();
    if (e.version != runners_[static_cast<std::size_t>(e.agent)].version) continue;
    now_ = e.t;
    ++stats_.events;
    on_event(e.agent, e.t);
  }

  if (options_.repair) repair(ids, result);

  for (std::size_t a = 0; a < paths_.size(); ++a) {
    const SourcePath& p = paths_[a];
    const Runner& r = runners_[a];
    stats_.moves += static_cast<std::size_t>(p.moves());
    if (r.mode != Mode::done || p.parked) {
      // Before and after count the same agents; the stuck ones apart (an
      // agent the source has no path for among them: it stays parked).
      stats_.stuck_ids.push_back(ids[a]);
      stats_.stuck_source_sum_of_costs += p.cost;
      if (p.parked) stats_.parked_ids.push_back(ids[a]);
      const State& last = r.states.back();
      if (!p.parked && last.x == p.cells.back().x && last.y == p.cells.back().y)
        stats_.stuck_at_goal_ids.push_back(ids[a]);
      continue;
    }
    stats_.source_sum_of_costs += p.cost;
    stats_.source_makespan = std::max(stats_.source_makespan, p.cost);
    stats_.sum_of_costs += r.cost;
    stats_.makespan = std::max(stats_.makespan, r.cost);
  }
  if (stats_.source_sum_of_costs > 0.0)
    stats_.stretch = stats_.sum_of_costs / stats_.source_sum_of_costs;
  std::vector<std::pair<int, double>> held;
  for (std::size_t a = 0; a < runners_.size(); ++a) {
    if (runners_[a].held_s > 0.0) held.emplace_back(ids[a], runners_[a].held_s);
  }
  std::sort(held.begin(), held.end(), [](const auto& x, const auto& y) {
    return x.second != y.second ? x.second > y.second : x.first < y.first;
  });
  if (held.size() > 5) held.resize(5);
  stats_.held_longest = std::move(held);
  std::sort(stats_.stuck_ids.begin(), stats_.stuck_ids.end());
  std::sort(stats_.stuck_at_goal_ids.begin(), stats_.stuck_at_goal_ids.end());
  std::sort(stats_.parked_ids.begin(), stats_.parked_ids.end());

  result.complete = stats_.stuck_ids.empty() && (result.deadlocks.empty() || options_.repair);
  result.plan.map = source_.map;
  result.plan.model = options_.model;
  result.plan.planner = Json::object();
  result.plan.planner["algorithm"] = "execute";
  // Executing an executed plan again keeps the first planner as the
  // source, so the metadata does not nest one level deeper on each run.
  const Json& planner = source_.planner;
  const bool executed = planner.is_object() && planner.contains("algorithm") &&
                        planner["algorithm"] == "execute" && planner.contains("source");
  result.plan.planner["source"] = executed ? planner["source"] : planner;
  if (options_.delays.probability > 0.0 && options_.delays.max_s > 0.0) {
    result.plan.planner["delays"] = {{"probability", options_.delays.probability},
                                     {"max_s", options_.delays.max_s},
                                     {"seed", options_.delays.seed}};
  }
  for (std::size_t a = 0; a < runners_.size(); ++a) {
    const std::vector<State>& states = runners_[a].states;
    if (states.back().t > limits::kMaxStateMagnitude)
      throw InputError("--delay", "",
                       "agent " + std::to_string(ids[a]) +
                           " would reach t = " + message_number(states.back().t) +
                           " s, past the plan bound of 1e9 s: shorten the holds");
  }
  if (result.complete || options_.partial) {
    for (std::size_t a = 0; a < paths_.size(); ++a) {
      PlanAgent agent;
      agent.id = source_.agents[a].id;
      agent.goal = source_.agents[a].goal;
      const Cell start = paths_[a].cells.front();
      agent.start = Point{static_cast<double>(start.x), static_cast<double>(start.y)};
      agent.states = std::move(runners_[a].states);
      stats_.states += agent.states.size();
      result.plan.agents.push_back(std::move(agent));
    }
  }
  result.stats = std::move(stats_);
  return result;
}

// The chosen order's run (Passing: without delays the cheaper of the two).
ExecuteResult drive(const Plan& source, const ExecuteOptions& options) {
  const Prepared prepared = prepare(source, options);
  if (options.passing == Passing::fixed) return Execution(source, options, prepared, false).run();
  ExecuteResult switched = Execution(source, options, prepared, true).run();
  const bool delays = options.delays.probability > 0.0 && options.delays.max_s > 0.0;
  if (switched.stats.passing != Passing::switched || delays) return switched;
  // Without delays the run is known before it starts: the fixed order
  // bounds it, so switching never costs more.
  ExecuteResult fixed = Execution(source, options, prepared, false).run();
  if (fixed.stats.sum_of_costs <= switched.stats.sum_of_costs) {
    fixed.stats.reversals = switched.stats.reversals;
    fixed.stats.fixed_sum_of_costs = fixed.stats.sum_of_costs;
    return fixed;
  }
  switched.stats.fixed_sum_of_costs = fixed.stats.sum_of_costs;
  return switched;
}

}  // namespace

Json execution_figures(const ExecuteResult& r) {
  const ExecuteStats& s = r.stats;
  Json held = Json::array();
  for (const auto& [id, seconds] : s.held_longest)
    held.push_back({{"agent", id}, {"hold_s", seconds}});
  Json deadlocks = Json::array();
  for (const Deadlock& d : r.deadlocks) {
    Json cells = Json::array();
    for (const Point& c : d.cells) cells.push_back({c.x, c.y});
    deadlocks.push_back({{"agents", d.agent_ids}, {"cells", cells}, {"source_t", d.source_t}});
  }
  Json repaired = Json::array();
  for (const Repaired& x : r.repaired)
    repaired.push_back({{"agent", x.agent_id}, {"cell", {x.cell.x, x.cell.y}}, {"t", x.t}});
  return {{"source_sum_of_costs", s.source_sum_of_costs},
          {"source_makespan", s.source_makespan},
          {"sum_of_costs", s.sum_of_costs},
          {"makespan", s.makespan},
          {"stretch", s.stretch},
          {"holds", s.holds},
          {"hold_s", s.hold_s},
          {"random_holds", s.delays},
          {"random_hold_s", s.delay_s},
          {"held_longest", held},
          {"stuck", s.stuck_ids},
          {"stuck_source_sum_of_costs", s.stuck_source_sum_of_costs},
          {"stuck_at_goal", s.stuck_at_goal_ids},
          {"parked", s.parked_ids},
          {"deadlocks", deadlocks},
          {"repaired", repaired},
          {"passing", s.passing == Passing::switched ? "switch" : "fixed"},
          {"reversals", s.reversals},
          {"fixed_sum_of_costs", s.fixed_sum_of_costs},
          {"moves", s.moves},
          {"events", s.events},
          {"states", s.states}};
}

ExecuteResult execute_plan(const Plan& source, const ExecuteOptions& options) {
  ExecuteResult r = drive(source, options);
  if (r.stats.passing == Passing::switched && r.plan.planner.is_object())
    r.plan.planner["passing"] = "switch";
  if (r.plan.planner.is_object()) r.plan.planner["execution"] = execution_figures(r);
  return r;
}

}  // namespace mapfkc::execute
