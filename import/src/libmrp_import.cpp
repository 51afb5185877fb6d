#include "mapfkc/import/libmrp_import.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/import/classical_path.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/map_file.hpp"

namespace mapfkc::import {
namespace {

std::string where(const YAML::Mark& mark) {
  if (mark.is_null()) return "";
  return text_location(static_cast<std::size_t>(mark.line) + 1,
                       static_cast<std::size_t>(mark.column) + 1);
}

/// Reads YAML nodes of one file, every error naming the node's position.
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  YAML::Node load(std::string_view text) const {
    try {
      return YAML::Load(std::string(text));
    } catch (const YAML::Exception& e) {
      throw InputError(file_, where(e.mark), "malformed YAML: " + e.msg);
    }
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw InputError(file_, where(node.Mark()), message);
  }

  const YAML::Node& map(const YAML::Node& node, const std::string& what) const {
    if (!node.IsMap()) fail(node, what + " must be a mapping");
    return node;
  }

  YAML::Node field(const YAML::Node& parent, const char* key, const std::string& what) const {
    const YAML::Node value = map(parent, what)[key];
    if (!value) fail(parent, what + " has no '" + key + "'");
    return value;
  }

  int integer(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be an integer");
    const std::string& text = node.Scalar();
    const std::optional<int> value = read_integer<int>(text);
    if (!value) fail(node, what + " must be an integer, found '" + text + "'");
    return *value;
  }

  Cell pair(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence() || node.size() != 2) fail(node, what + " must be [x, y]");
    return {integer(node[0], what + " x"), integer(node[1], what + " y")};
  }

  Cell on_grid(const YAML::Node& node, const Grid& grid, const std::string& what) const {
    const Cell c = pair(node, what);
    if (!grid.in_bounds(c)) {
      fail(node, what + " (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
                     ") is outside the " + std::to_string(grid.width()) + "x" +
                     std::to_string(grid.height()) + " map");
    }
    return c;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

Grid read_grid(const YamlReader& yaml, const YAML::Node& root) {
  const YAML::Node map = yaml.field(root, "map", "the file");
  const Cell size = yaml.pair(yaml.field(map, "dimensions", "map"), "map dimensions");
  if (size.x <= 0 || size.y <= 0 || size.x > limits::kMaxMapSide || size.y > limits::kMaxMapSide ||
      static_cast<long long>(size.x) * size.y > limits::kMaxMapCells) {
    yaml.fail(map["dimensions"], "map dimensions must be positive and within the limit");
  }
  std::vector<std::string> rows(static_cast<std::size_t>(size.y),
                                std::string(static_cast<std::size_t>(size.x), '.'));
  Grid empty(rows);
  const YAML::Node obstacles = map["obstacles"];
  if (obstacles && !obstacles.IsNull()) {
    if (!obstacles.IsSequence()) yaml.fail(obstacles, "map obstacles must be a list of [x, y]");
    for (const YAML::Node& obstacle : obstacles) {
      const Cell c = yaml.on_grid(obstacle, empty, "obstacle");
      rows[static_cast<std::size_t>(c.y)][static_cast<std::size_t>(c.x)] = '@';
    }
  }
  return Grid(std::move(rows));
}

/// N of a name "agentN"; InputError otherwise.
int agent_number(const YamlReader& yaml, const YAML::Node& node, const std::string& name) {
  constexpr std::string_view prefix = "agent";
  int id = -1;
  if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0) {
    id = read_integer<int>(std::string_view(name).substr(prefix.size())).value_or(-1);
  }
  if (id < 0) yaml.fail(node, "agent name '" + name + "' is not of the form agentN");
  return id;
}

struct Entry {
  Cell cell;
  int t = 0;
  YAML::Node node;
};

std::vector<Entry> read_entries(const YamlReader& yaml, const YAML::Node& list, const Grid& grid,
                                const std::string& name) {
  std::vector<Entry> entries;
  if (list.IsNull()) return entries;
  if (!list.IsSequence()) yaml.fail(list, name + ": expected a list of {x, y, t}");
  for (const YAML::Node& item : list) {
    const std::string what = name + " entry " + std::to_string(entries.size());
    Entry e{{yaml.integer(yaml.field(item, "x", what), what + " x"),
             yaml.integer(yaml.field(item, "y", what), what + " y")},
            yaml.integer(yaml.field(item, "t", what), what + " t"),
            item};
    if (!grid.in_bounds(e.cell)) {
      yaml.fail(item, what + ": (" + std::to_string(e.cell.x) + ", " + std::to_string(e.cell.y) +
                          ") is outside the map");
    }
    if (e.t < 0 || (!entries.empty() && e.t <= entries.back().t)) {
      yaml.fail(item, what + ": t = " + std::to_string(e.t) + " must be >= 0 and increase");
    }
    if (e.t > static_cast<int>(limits::kMaxImportStates))
      yaml.fail(item, what + ": t is too large");
    entries.push_back(std::move(e));
  }
  return entries;
}

/// The cells of a schedule with each time gap cut to one wait: `ticks[i]` is
/// the timestep of `cells[i]` since the first entry. A gap is a wait in the
/// earlier cell, then the move in the last step; since the writer merges a
/// wait into one interval, the states of the short path only need their
/// times mapped back (timed_states), so memory follows the entries, not
/// the numbers in `t`.
struct SparsePath {
  std::vector<Cell> cells;
  std::vector<long long> ticks;
};

SparsePath fill_timesteps(const YamlReader& yaml, const std::vector<Entry>& entries,
                          const std::string& name) {
  SparsePath path{{entries.front().cell}, {0}};
  const long long t0 = entries.front().t;
  for (std::size_t k = 1; k < entries.size(); ++k) {
    const Entry& a = entries[k - 1];
    const Entry& b = entries[k];
    if (std::abs(a.cell.x - b.cell.x) + std::abs(a.cell.y - b.cell.y) > 1) {
      yaml.fail(b.node, name + " jumps from (" + std::to_string(a.cell.x) + ", " +
                            std::to_string(a.cell.y) + ") to (" + std::to_string(b.cell.x) + ", " +
                            std::to_string(b.cell.y) + "); a step moves at most one cell");
    }
    if (b.t - a.t > 1) {
      path.cells.push_back(a.cell);
      path.ticks.push_back(static_cast<long long>(b.t) - 1 - t0);
    }
    path.cells.push_back(b.cell);
    path.ticks.push_back(static_cast<long long>(b.t) - t0);
  }
  return path;
}

/// classical_path_states of the short path, each state at its real time
/// (states fall on ticks of the short path, see SparsePath).
std::vector<State> timed_states(const SparsePath& path, long long first_tick, double dt_s) {
  std::vector<State> states = classical_path_states(path.cells, 1.0);
  for (State& s : states) {
    const auto index = static_cast<std::size_t>(std::llround(s.t));
    s.t = static_cast<double>(first_tick + path.ticks[index]) * dt_s;
    s.v /= dt_s;
  }
  return states;
}

Point point_of(Cell c) { return {static_cast<double>(c.x), static_cast<double>(c.y)}; }

}  // namespace

LmrpInput parse_lmrp_input(std::string_view text, const std::string& file) {
  const YamlReader yaml(file);
  const YAML::Node root = yaml.load(text);
  try {
    LmrpInput input;
    input.grid = read_grid(yaml, yaml.map(root, "the file"));
    const YAML::Node agents = root["agents"];
    if (agents && !agents.IsNull()) {
      if (!agents.IsSequence()) yaml.fail(agents, "agents must be a list");
      for (const YAML::Node& agent : agents) {
        const std::string what = "agent " + std::to_string(input.agents.size());
        const YAML::Node name = yaml.field(agent, "name", what);
        if (!name.IsScalar()) yaml.fail(name, what + " name must be a string");
        input.agents.push_back({name.Scalar(),
                                yaml.on_grid(yaml.field(agent, "start", what), input.grid, "start"),
                                yaml.on_grid(yaml.field(agent, "goal", what), input.grid, "goal")});
        agent_number(yaml, name, name.Scalar());
        if (input.agents.size() > limits::kMaxAgents) yaml.fail(agent, "too many agents");
      }
    }
    return input;
  } catch (const YAML::Exception& e) {
    throw InputError(file, where(e.mark), e.msg);
  }
}

LmrpInput read_lmrp_input(const std::filesystem::path& path) {
  return parse_lmrp_input(read_text_file(path), path.string());
}

Plan parse_lmrp_schedule(std::string_view text, const std::string& file, const MapRef& map,
                         const std::vector<LmrpAgent>& agents, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw InputError(file, "", "the timestep duration dt must be a positive number of seconds");
  }
  const YamlReader yaml(file);
  const YAML::Node root = yaml.load(text);
  std::map<std::string, const LmrpAgent*> known;
  for (const LmrpAgent& agent : agents) known[agent.name] = &agent;
  Plan plan;
  plan.map = map;
  plan.model = Model{defaults::kClassicalRadius, 1.0 / dt_s, std::nullopt, std::nullopt, 0.0};
  plan.planner = Json{{"imported", "libmrp"},
                      {"file", std::filesystem::path(file).filename().string()},
                      {"dt", dt_s}};
  Json without_path = Json::array();
  std::size_t states = 0;
  try {
    const YAML::Node schedule =
        yaml.map(yaml.field(yaml.map(root, "the file"), "schedule", "the file"), "schedule");
    for (const auto& item : schedule) {
      const std::string name = item.first.as<std::string>();
      PlanAgent agent;
      agent.id = agent_number(yaml, item.first, name);
      const auto it = known.find(name);
      const LmrpAgent* input = it == known.end() ? nullptr : it->second;
      if (input) known.erase(it);
      const std::vector<Entry> entries = read_entries(yaml, item.second, map.grid, name);
      if (input) agent.start = point_of(input->start);
      if (entries.empty()) {
        without_path.push_back(agent.id);
        if (!input) continue;
        agent.goal = point_of(input->goal);
        agent.states = {State{0.0, agent.start->x, agent.start->y, kHeadingEast, 0.0}};
      } else {
        const SparsePath path = fill_timesteps(yaml, entries, name);
        const double end_s = static_cast<double>(entries.back().t) * dt_s;
        if (end_s > limits::kMaxStateMagnitude) {
          yaml.fail(entries.back().node, name + " ends at " + message_number(end_s, 10) +
                                             " s, beyond a plan's limit of 1e9 s");
        }
        agent.goal = input ? point_of(input->goal) : point_of(path.cells.back());
        agent.states = timed_states(path, entries.front().t, dt_s);
        states += agent.states.size();
        if (states > limits::kMaxImportStates) yaml.fail(item.second, "the schedule is too large");
      }
      plan.agents.push_back(std::move(agent));
      if (plan.agents.size() > limits::kMaxAgents) yaml.fail(item.first, "too many agents");
    }
  } catch (const YAML::Exception& e) {
    throw InputError(file, where(e.mark), e.msg);
  }
  // Agents of the input that the schedule leaves out are not dropped: each
  // stays at its start without a path, so its goal is reported unreached.
  for (const auto& [name, input] : known) {
    PlanAgent agent;
    // agent_number checked the name "agentN" when the input was read.
    agent.id = read_integer<int>(std::string_view(name).substr(5)).value();
    agent.start = point_of(input->start);
    agent.goal = point_of(input->goal);
    agent.states = {State{0.0, agent.start->x, agent.start->y, kHeadingEast, 0.0}};
    without_path.push_back(agent.id);
    plan.agents.push_back(std::move(agent));
  }
  if (plan.agents.empty()) throw InputError(file, "", "the schedule has no agents");
  std::sort(plan.agents.begin(), plan.agents.end(),
            [](const PlanAgent& a, const PlanAgent& b) { return a.id < b.id; });
  for (std::size_t k = 1; k < plan.agents.size(); ++k) {
    if (plan.agents[k].id == plan.agents[k - 1].id) {
      throw InputError(file, "", "agent" + std::to_string(plan.agents[k].id) + " appears twice");
    }
  }
  std::sort(without_path.begin(), without_path.end());
  if (!without_path.empty()) plan.planner["without_path"] = without_path;
  return plan;
}

Plan read_lmrp_schedule(const std::filesystem::path& path, const std::filesystem::path& map_file,
                        double dt_s) {
  const std::string map_text = read_text_file(map_file);
  std::vector<LmrpAgent> agents;
  MapRef map;
  if (map_file_kind(map_text) == MapFileKind::lmrp_yaml) {
    LmrpInput input = parse_lmrp_input(map_text, map_file.string());
    map.grid = std::move(input.grid);
    agents = std::move(input.agents);
  } else {
    map = read_map_file(map_file);
  }
  return parse_lmrp_schedule(read_text_file(path), path.string(), map, agents, dt_s);
}

bool looks_like_lmrp_schedule(std::string_view head) {
  return head.find("schedule:") != std::string_view::npos &&
         head.find("agent") != std::string_view::npos;
}

}  // namespace mapfkc::import
