#include "mapfkc/import/lorr_import.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <optional>
#include <string_view>

#include "lorr_tasks.hpp"
#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/direction.hpp"
#include "mapfkc/format/json_cursor.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/model.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/import/classical_path.hpp"

namespace mapfkc::import {
namespace {

/// No agent's replay may be longer than this many ticks (2026 run lengths
/// are checked before they are expanded).
constexpr long long kMaxTicksPerAgent = 1LL << 22;
/// Over all agents: bounds the replay's time, not memory (a run-length 2026
/// path can name many ticks in few bytes). 10 000 agents × 5 000 ticks at
/// 20 ticks per action fit; memory is bounded by the states the compressed
/// plan keeps (limits::kMaxPlanStates).
constexpr long long kMaxTicks = 1LL << 30;

enum class ActionModel { mapf_t, mapf };

struct Run {
  char action = 'W';
  long long ticks = 1;
};

bool valid_action(char a, ActionModel model) {
  if (a == 'W' || a == 'T') return true;
  return model == ActionModel::mapf_t ? (a == 'F' || a == 'R' || a == 'C')
                                      : (a == 'U' || a == 'D' || a == 'L' || a == 'R');
}

std::string allowed_actions(ActionModel model) {
  return model == ActionModel::mapf_t ? "F, R, C, W or T" : "U, D, L, R, W or T";
}

[[noreturn]] void fail_at(const JsonCursor& at, std::size_t offset, const std::string& message) {
  at.fail("character " + std::to_string(offset + 1) + ": " + message);
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// 2023 and 2024: "F,R,W,…", one action per tick.
std::vector<Run> parse_action_list(const std::string& text, const JsonCursor& at,
                                   ActionModel model) {
  std::vector<Run> runs;
  std::size_t pos = 0;
  while (pos < text.size()) {
    while (pos < text.size() && is_space(text[pos])) ++pos;
    if (pos >= text.size()) break;
    const char a = text[pos];
    if (!valid_action(a, model)) {
      fail_at(
          at, pos,
          "expected an action " + allowed_actions(model) + ", found '" + std::string(1, a) + "'");
    }
    runs.push_back({a, 1});
    if (static_cast<long long>(runs.size()) > kMaxTicksPerAgent)
      fail_at(at, pos, "more than " + std::to_string(kMaxTicksPerAgent) + " actions");
    ++pos;
    while (pos < text.size() && is_space(text[pos])) ++pos;
    if (pos >= text.size()) break;
    if (text[pos] != ',') fail_at(at, pos, "expected ',' between actions");
    ++pos;
  }
  return runs;
}

/// Reads digits at `pos` as a non-negative integer no larger than `max`.
long long read_count(const std::string& text, std::size_t& pos, const JsonCursor& at,
                     const char* what, long long max) {
  const std::size_t begin = pos;
  while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) ++pos;
  if (pos == begin) fail_at(at, begin, std::string("expected ") + what);
  const std::optional<long long> value =
      read_integer<long long>(std::string_view(text).substr(begin, pos - begin));
  if (!value || *value > max)  // only digits, so refused only when out of range
    fail_at(at, begin, std::string(what) + " is larger than " + std::to_string(max));
  return *value;
}

void expect_char(const std::string& text, std::size_t& pos, char c, const JsonCursor& at) {
  if (pos >= text.size() || text[pos] != c)
    fail_at(at, pos,
            std::string("expected '") + c + "' in a segment [(tick,row,col,dir,counter):(A n,…)]");
  ++pos;
}

/// 2026: "[(tick,row,col,dir,counter):(F 10,W 3,…)][(…):(…)]…". The segment
/// heads repeat the start state in the start-kit's writer, so only their
/// tick is checked (segments must follow each other without gaps).
std::vector<Run> parse_segments(const std::string& text, const JsonCursor& at, ActionModel model) {
  std::vector<Run> runs;
  long long tick = 0;
  std::size_t pos = 0;
  auto skip = [&] {
    while (pos < text.size() && is_space(text[pos])) ++pos;
  };
  for (skip(); pos < text.size(); skip()) {
    expect_char(text, pos, '[', at);
    expect_char(text, pos, '(', at);
    const std::size_t head = pos;
    const long long start = read_count(text, pos, at, "a start tick", kMaxTicksPerAgent);
    if (start != tick) {
      fail_at(at, head,
              "segment starts at tick " + std::to_string(start) +
                  ", the segments before it end at tick " + std::to_string(tick));
    }
    for (int field = 0; field < 4; ++field) {  // row, col, dir, counter: not trusted
      expect_char(text, pos, ',', at);
      if (pos < text.size() && text[pos] == '-') ++pos;
      read_count(text, pos, at, "an integer", 1LL << 40);
    }
    expect_char(text, pos, ')', at);
    expect_char(text, pos, ':', at);
    expect_char(text, pos, '(', at);
    for (bool first = true; pos < text.size() && text[pos] != ')'; first = false) {
      if (!first) expect_char(text, pos, ',', at);
      skip();
      const char a = pos < text.size() ? text[pos] : '\0';
      if (!valid_action(a, model)) {
        fail_at(at, pos, "expected an action " + allowed_actions(model) + " and a tick count");
      }
      ++pos;
      expect_char(text, pos, ' ', at);
      const long long n = read_count(text, pos, at, "a tick count", kMaxTicksPerAgent);
      tick += n;
      if (tick > kMaxTicksPerAgent)
        fail_at(at, pos, "more than " + std::to_string(kMaxTicksPerAgent) + " ticks");
      if (n > 0) runs.push_back({a, n});
    }
    expect_char(text, pos, ')', at);
    expect_char(text, pos, ']', at);
  }
  return runs;
}

/// The start-kit's agent state: a cell, an orientation (0 E, 1 S, 2 W,
/// 3 N) and the counter of the action in progress. An action completes after
/// `max_count` ticks of it; a W pauses it; mid-move the agent is
/// count/max_count of a cell ahead (ActionModelWithRotate::result_state and
/// get_real_locations).
class AgentReplay {
 public:
  AgentReplay(int row, int col, int orientation, int max_count, ActionModel model)
      : row_(row), col_(col), dir_(orientation), max_(max_count), model_(model) {}

  TickPose pose() const {
    const double frac = static_cast<double>(count_) / max_;
    TickPose p{static_cast<double>(col_), static_cast<double>(row_), std::nullopt};
    if (kind_ == Kind::moving && count_ > 0) {
      p.x += frac * kGridDirections[static_cast<std::size_t>(dir_)].dx;
      p.y += frac * kGridDirections[static_cast<std::size_t>(dir_)].dy;
    }
    if (model_ == ActionModel::mapf_t) {
      double heading = 90.0 * dir_;
      if (kind_ == Kind::turning && count_ > 0) heading += turn_sign_ * 90.0 * frac;
      p.heading_deg = heading;
    }
    return p;
  }

  void step(char action) {
    if (action == 'W' || action == 'T') return;
    if (model_ == ActionModel::mapf) {
      dir_ = action == 'R' ? 0 : action == 'D' ? 1 : action == 'L' ? 2 : 3;
      advance_move();
    } else if (action == 'F') {
      advance_move();
    } else {
      turn_sign_ = action == 'R' ? 1 : -1;
      if (tick()) {
        dir_ = (dir_ + turn_sign_ + 4) % 4;
        kind_ = Kind::none;
      } else {
        kind_ = Kind::turning;
      }
    }
  }

 private:
  enum class Kind { none, moving, turning };

  bool tick() {
    if (++count_ < max_) return false;
    count_ = 0;
    return true;
  }
  void advance_move() {
    if (tick()) {
      col_ += kGridDirections[static_cast<std::size_t>(dir_)].dx;
      row_ += kGridDirections[static_cast<std::size_t>(dir_)].dy;
      kind_ = Kind::none;
    } else {
      kind_ = Kind::moving;
    }
  }

  int row_;
  int col_;
  int dir_;
  int max_;
  ActionModel model_;
  int count_ = 0;
  Kind kind_ = Kind::none;
  int turn_sign_ = 1;
};

int orientation_of(const JsonCursor& start, ActionModel model) {
  const std::size_t size = start.array_size(2);
  if (model == ActionModel::mapf) return 0;  // "N/A" or anything: no orientation
  if (size < 3) start.fail("expected [row, column, orientation]");
  const std::string letter = start[2].string();
  static constexpr std::array<std::string_view, 4> kLetters{"E", "S", "W", "N"};
  for (std::size_t i = 0; i < kLetters.size(); ++i) {
    if (letter == kLetters[i]) {
      // The start-kit's writer falls through from "S" and appends "W" too.
      const bool extra_ok = size == 3 || (size == 4 && i == 1 && start[3].value() == "W");
      if (!extra_ok) start.fail("expected [row, column, orientation]");
      return static_cast<int>(i);
    }
  }
  start[2].fail("expected an orientation \"E\", \"S\", \"W\" or \"N\", found \"" + letter + "\"");
}

struct Header {
  LorrGeneration generation = LorrGeneration::y2023;
  ActionModel model = ActionModel::mapf_t;
  int max_count = 1;
  std::size_t agents = 0;
};

Header read_header(const JsonCursor& root) {
  root.expect_object();
  Header h;
  if (auto v = root.find("version")) {
    const std::string name = v->string();
    if (name == "2024 LoRR") {
      h.generation = LorrGeneration::y2024;
    } else if (name == "2026 LoRR") {
      h.generation = LorrGeneration::y2026;
    } else {
      v->fail("unknown LoRR version \"" + name +
              "\" (known: none for 2023, \"2024 LoRR\", \"2026 LoRR\")");
    }
  }
  const JsonCursor model = root["actionModel"];
  const std::string model_name = model.string();
  if (model_name == "MAPF") {
    h.model = ActionModel::mapf;
  } else if (model_name != "MAPF_T") {
    model.fail("unknown action model \"" + model_name + "\" (known: \"MAPF_T\", \"MAPF\")");
  }
  if (h.generation == LorrGeneration::y2026) {
    h.max_count = 10;  // PlanViz's default when the field is absent
    if (auto c = root.find("agentMaxCounter")) {
      h.max_count = c->integer();
      if (h.max_count <= 0 || h.max_count > 1000000) c->fail("must be a positive integer");
    }
  }
  const JsonCursor team = root["teamSize"];
  const int agents = team.integer();
  // teamSize 0 would import nothing and call it feasible.
  if (agents < 1 || static_cast<std::size_t>(agents) > limits::kMaxAgents)
    team.fail("must be between 1 and " + std::to_string(limits::kMaxAgents));
  h.agents = static_cast<std::size_t>(agents);
  return h;
}

const char* generation_name(LorrGeneration g) {
  return g == LorrGeneration::y2023 ? "2023" : g == LorrGeneration::y2024 ? "2024" : "2026";
}

std::string model_name(ActionModel m) { return m == ActionModel::mapf_t ? "MAPF_T" : "MAPF"; }

/// A run of 10 000 agents × 5 000 ticks is a document of hundreds of MB:
/// its tasks are read first and their JSON dropped, each path's string is
/// dropped once replayed, so that the document and the plan are not held
/// whole at once.
Plan build_plan(Json& document, const std::string& file, const MapRef& map, double dt_s,
                LorrPaths paths) {
  const JsonCursor root(document, file);
  const Header h = read_header(root);
  const char* field = paths == LorrPaths::actual ? "actualPaths" : "plannerPaths";
  const double tick_s = dt_s / h.max_count;
  // The events and schedules are the executed run's: judged against the
  // planner's paths they would disagree wherever the two differ.
  std::optional<RunTasks> tasks;
  if (paths == LorrPaths::actual) {
    tasks = lorr::read_run_tasks(
        root,
        h.generation == LorrGeneration::y2023 ? lorr::TaskLayout::y2023 : lorr::TaskLayout::y2024,
        h.agents, map.grid, tick_s);
  }
  for (const char* read : {"tasks", "events", "actualSchedule", "plannerSchedule",
                           paths == LorrPaths::actual ? "plannerPaths" : "actualPaths"}) {
    document.erase(read);
  }
  // Every agent of the file or none: a path beyond teamSize is not dropped,
  // the file is refused. Starts beyond teamSize are not agents: the start
  // kit lists a start per task in MAPF files (PlanViz's 2023 example has 300
  // agents and 409 starts), and its tools read the first teamSize.
  const std::string team = "teamSize says " + std::to_string(h.agents) + " agents, ";
  const JsonCursor path_list = root[field];
  if (const std::size_t n = path_list.array_size(h.agents); n != h.agents)
    path_list.fail(team + "the file has " + std::to_string(n) + " paths");
  const JsonCursor starts = root["start"];
  if (const std::size_t n = starts.array_size(); n < h.agents)
    starts.fail(team + "the file has only " + std::to_string(n) + " starts");

  Plan plan;
  plan.agents.reserve(h.agents);
  plan.map = map;
  plan.model = Model{defaults::kClassicalRadius, 1.0 / dt_s, std::nullopt, std::nullopt,
                     h.model == ActionModel::mapf_t ? dt_s : 0.0};
  plan.planner = Json{{"imported", "lorr"},
                      {"version", generation_name(h.generation)},
                      {"action_model", model_name(h.model)},
                      {"paths", field},
                      {"file", std::filesystem::path(file).filename().string()},
                      {"dt", dt_s}};
  if (h.generation == LorrGeneration::y2026) plan.planner["agentMaxCounter"] = h.max_count;
  long long total_ticks = 0;
  std::size_t total_states = 0;
  std::vector<TickPose> poses;
  for (std::size_t i = 0; i < h.agents; ++i) {
    const JsonCursor start = starts[i];
    start.array_size(2);
    const int row = start[0].integer();
    const int col = start[1].integer();
    if (!map.grid.in_bounds(col, row)) {
      start.fail("start (row " + std::to_string(row) + ", column " + std::to_string(col) +
                 ") is outside the " + std::to_string(map.grid.width()) + "x" +
                 std::to_string(map.grid.height()) + " map");
    }
    const JsonCursor path = path_list[i];
    std::string actions = path.string();
    document[field][i] = Json();  // the copy in `actions` is all that is needed now
    const std::vector<Run> runs = h.generation == LorrGeneration::y2026
                                      ? parse_segments(actions, path, h.model)
                                      : parse_action_list(actions, path, h.model);
    poses.clear();
    AgentReplay replay(row, col, orientation_of(start, h.model), h.max_count, h.model);
    poses.push_back(replay.pose());
    for (const Run& run : runs) {
      total_ticks += run.ticks;
      if (total_ticks > kMaxTicks)
        path.fail("the run has more than " + std::to_string(kMaxTicks) + " ticks over all agents");
      for (long long t = 0; t < run.ticks; ++t) {
        replay.step(run.action);
        poses.push_back(replay.pose());
      }
    }
    PlanAgent agent;
    agent.id = static_cast<int>(i);
    agent.start = Point{static_cast<double>(col), static_cast<double>(row)};
    agent.goal = Point{poses.back().x, poses.back().y};
    agent.states = pose_path_states(poses, tick_s, StraightRuns::one_piece);
    total_states += agent.states.size();
    if (total_states > limits::kMaxPlanStates)
      path.fail("the plan has more than the limit of " + std::to_string(limits::kMaxPlanStates) +
                " states over all agents");
    plan.agents.push_back(std::move(agent));
  }
  plan.run = std::move(tasks);
  return plan;
}

}  // namespace

Plan parse_lorr_output(std::string_view text, const std::string& file, const MapRef& map,
                       double dt_s, LorrPaths paths) {
  check_timestep(dt_s, file);
  Json document = parse_json_text(text, file);
  return build_plan(document, file, map, dt_s, paths);
}

Plan read_lorr_output(const std::filesystem::path& path, const MapRef& map, double dt_s,
                      LorrPaths paths) {
  const std::string file = path.string();
  check_timestep(dt_s, file);
  Json document;
  {
    const std::string text = read_text_file(path);  // freed before the plan is built
    document = parse_json_text(text, file);
  }
  return build_plan(document, file, map, dt_s, paths);
}

bool lorr_recognises(std::string_view head) {
  return head.find("\"actionModel\"") != std::string_view::npos &&
         (head.find("\"MAPF_T\"") != std::string_view::npos ||
          head.find("\"MAPF\"") != std::string_view::npos);
}

}  // namespace mapfkc::import
