#include "mapfkc/import/lacam_import.hpp"

#include <cctype>
#include <cmath>
#include <optional>

#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/model.hpp"
#include "mapfkc/format/text_lines.hpp"
#include "mapfkc/import/classical_path.hpp"
#include "mapfkc/import/importer.hpp"

namespace mapfkc::import {
namespace {

struct CellList {
  std::vector<Cell> cells;
  std::vector<double> headings;  // per cell when the file writes orientations
  std::vector<int> columns;      // 1-based column of each "(" for messages
};

/// Kei18's orientation tokens (mapf-visualizer): X_PLUS east, Y_PLUS south
/// (rows grow downwards), X_MINUS west, Y_MINUS north.
std::optional<double> heading_of_token(std::string_view token) {
  if (token == "X_PLUS") return kHeadingEast;
  if (token == "Y_PLUS") return kHeadingSouth;
  if (token == "X_MINUS") return kHeadingWest;
  if (token == "Y_MINUS") return kHeadingNorth;
  return std::nullopt;
}

int column_at(std::size_t offset) { return static_cast<int>(offset) + 1; }

/// Parses "(x,y),(x,y),…" from `pos` to the end of the line; a trailing
/// comma and spaces around the items are allowed.
CellList parse_cells(const TextLine& line, std::size_t pos, const Grid& grid) {
  const std::string_view text = line.text;
  auto skip_spaces = [&] {
    while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t')) ++pos;
  };
  auto number_until = [&](char stop, const char* field) {
    const std::size_t end = text.find(stop, pos);
    if (end == std::string_view::npos) {
      line.fail(column_at(pos), std::string("expected '") + stop + "' after the " + field);
    }
    const int value = parse_int(line, trim(text.substr(pos, end - pos)), field);
    pos = end + 1;
    return value;
  };
  CellList list;
  for (;;) {
    skip_spaces();
    if (pos >= text.size()) break;
    if (text[pos] != '(') line.fail(column_at(pos), "expected '(' to open a position (x,y)");
    const std::size_t open = pos++;
    const int x = number_until(',', "x coordinate");
    const std::size_t close = text.find(')', pos);
    const std::size_t comma = text.find(',', pos);
    int y = 0;
    if (comma != std::string_view::npos && (close == std::string_view::npos || comma < close)) {
      y = number_until(',', "y coordinate");
      const std::size_t token_at = pos;
      const std::size_t end = text.find(')', pos);
      if (end == std::string_view::npos)
        line.fail(column_at(pos), "expected ')' after the orientation");
      const std::string_view token = trim(text.substr(pos, end - pos));
      const std::optional<double> heading = heading_of_token(token);
      if (!heading) {
        line.fail(column_at(token_at),
                  "expected an orientation X_PLUS, Y_PLUS, X_MINUS or Y_MINUS, found '" +
                      std::string(token.substr(0, 40)) + "'");
      }
      list.headings.push_back(*heading);
      pos = end + 1;
    } else {
      y = number_until(')', "y coordinate");
    }
    if (!list.headings.empty() && list.headings.size() != list.cells.size() + 1) {
      line.fail(column_at(open), "positions with and without orientation on one line");
    }
    if (!grid.in_bounds(x, y)) {
      line.fail(column_at(open), "position (" + std::to_string(x) + "," + std::to_string(y) +
                                     ") is outside the " + std::to_string(grid.width()) + "x" +
                                     std::to_string(grid.height()) + " map");
    }
    list.cells.push_back({x, y});
    list.columns.push_back(column_at(open));
    if (list.cells.size() > limits::kMaxAgents) line.fail(column_at(open), "too many agents");
    skip_spaces();
    if (pos >= text.size()) break;
    if (text[pos] != ',') line.fail(column_at(pos), "expected ',' between positions");
    ++pos;
  }
  if (list.cells.empty()) line.fail(column_at(pos), "expected positions (x,y),(x,y),…");
  return list;
}

bool is_key(std::string_view key) {
  if (key.empty() || !(std::isalpha(static_cast<unsigned char>(key[0])) || key[0] == '_')) {
    return false;
  }
  for (char c : key) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

/// Everything the file says, before conversion.
struct Solution {
  std::optional<int> agents;
  std::optional<std::vector<Cell>> starts;
  std::optional<std::vector<Cell>> goals;
  std::string solver;
  std::vector<std::vector<Cell>> steps;       // steps[t][agent]
  std::vector<std::vector<double>> headings;  // headings[t][agent], empty without orientations
};

class SolutionReader {
 public:
  SolutionReader(std::string_view text, const std::string& file, const Grid& grid)
      : lines_(text, file), grid_(grid) {}

  Solution read() {
    read_header();
    read_steps();
    if (solution_.steps.empty()) lines_.fail_at_end("the solution has no timesteps");
    return std::move(solution_);
  }

 private:
  void read_header() {
    while (!lines_.done()) {
      const TextLine line = lines_.next();
      const std::string_view text = trim(line.text);
      if (text.empty()) continue;
      if (std::isdigit(static_cast<unsigned char>(text[0])) && text.find(':') < text.find('=')) {
        read_step(line);  // no header at all, as Kei18's mapf-visualizer accepts
        return;
      }
      const std::size_t eq = text.find('=');
      const std::string_view key = eq == std::string_view::npos ? text : trim(text.substr(0, eq));
      if (eq == std::string_view::npos || !is_key(key)) {
        line.fail(1,
                  "expected a 'key=value' line or 'solution=', found '" + std::string(text) + "'");
      }
      const std::size_t value_at =
          static_cast<std::size_t>(text.data() - line.text.data()) + eq + 1;
      const std::string_view value = trim(text.substr(eq + 1));
      if (key == "solution") {
        if (!value.empty()) line.fail(column_at(value_at), "expected nothing after 'solution='");
        return;
      }
      if (key == "agents") {
        solution_.agents = parse_int(line, value, "agents");
        if (*solution_.agents <= 0) line.fail(column_at(value_at), "agents must be positive");
      } else if (key == "starts") {
        solution_.starts = agent_cells(line, value_at, "starts");
      } else if (key == "goals") {
        solution_.goals = agent_cells(line, value_at, "goals");
      } else if (key == "solver") {
        solution_.solver = std::string(value);
      }
    }
    lines_.fail_at_end("no 'solution=' line");
  }

  std::vector<Cell> agent_cells(const TextLine& line, std::size_t pos, const std::string& what) {
    CellList list = parse_cells(line, pos, grid_);
    check_count(line, list.cells.size(), what);
    return std::move(list.cells);
  }

  void check_count(const TextLine& line, std::size_t count, const std::string& what) {
    if (!count_) {
      count_ = count;
      count_source_ = what;
    }
    if (solution_.agents && static_cast<std::size_t>(*solution_.agents) != count) {
      line.fail(1, what + " has " + std::to_string(count) + " agents, 'agents=' says " +
                       std::to_string(*solution_.agents));
    }
    if (count != *count_) {
      line.fail(1, what + " has " + std::to_string(count) + " agents, " + count_source_ + " has " +
                       std::to_string(*count_));
    }
  }

  void read_steps() {
    while (!lines_.done()) {
      const TextLine line = lines_.next();
      if (!trim(line.text).empty()) read_step(line);
    }
  }

  void read_step(const TextLine& line) {
    {
      const std::size_t colon = line.text.find(':');
      if (colon == std::string_view::npos) {
        line.fail(1, "expected a timestep line 't:(x,y),(x,y),…'");
      }
      const int t = parse_int(line, trim(line.text.substr(0, colon)), "timestep");
      const std::size_t expected = solution_.steps.size();
      if (t < 0 || static_cast<std::size_t>(t) != expected) {
        line.fail(1,
                  "expected timestep " + std::to_string(expected) + ", found " + std::to_string(t));
      }
      CellList list = parse_cells(line, colon + 1, grid_);
      check_count(line, list.cells.size(), "timestep " + std::to_string(t));
      if (!solution_.steps.empty()) check_adjacent(line, list, t);
      const bool oriented = !list.headings.empty();
      if (!solution_.steps.empty() && oriented != !solution_.headings.empty()) {
        line.fail(1, "timestep " + std::to_string(t) +
                         (oriented ? " has orientations, the timesteps before it have none"
                                   : " has no orientations, the timesteps before it have"));
      }
      // Each position becomes at most four states (formats.md, "Resource bounds").
      positions_ += list.cells.size();
      if (positions_ > limits::kMaxImportStates / 4) {
        line.fail(1, "the solution has more than " + std::to_string(limits::kMaxImportStates / 4) +
                         " positions, which could become more than the limit of " +
                         std::to_string(limits::kMaxImportStates) + " states");
      }
      solution_.steps.push_back(std::move(list.cells));
      if (oriented) solution_.headings.push_back(std::move(list.headings));
    }
  }

  void check_adjacent(const TextLine& line, const CellList& list, int t) {
    const std::vector<Cell>& before = solution_.steps.back();
    for (std::size_t i = 0; i < list.cells.size(); ++i) {
      const Cell a = before[i];
      const Cell b = list.cells[i];
      if (std::abs(a.x - b.x) + std::abs(a.y - b.y) > 1) {
        line.fail(list.columns[i], "agent " + std::to_string(i) + " jumps from (" +
                                       std::to_string(a.x) + "," + std::to_string(a.y) + ") to (" +
                                       std::to_string(b.x) + "," + std::to_string(b.y) +
                                       ") between timesteps " + std::to_string(t - 1) + " and " +
                                       std::to_string(t) +
                                       "; a classical plan moves at most one cell per step");
      }
    }
  }

  TextLines lines_;
  const Grid& grid_;
  Solution solution_;
  std::optional<std::size_t> count_;
  std::string count_source_;
  std::size_t positions_ = 0;
};

Point point_of(Cell c) { return {static_cast<double>(c.x), static_cast<double>(c.y)}; }

/// Agent i's states: turns over a timestep where the file writes
/// orientations, the classical conversion otherwise.
std::vector<State> agent_states(const Solution& solution, std::size_t i, double dt_s) {
  if (solution.headings.empty()) {
    std::vector<Cell> path;
    path.reserve(solution.steps.size());
    for (const std::vector<Cell>& step : solution.steps) path.push_back(step[i]);
    return classical_path_states(path, dt_s);
  }
  std::vector<OrientedCell> path;
  path.reserve(solution.steps.size());
  for (std::size_t t = 0; t < solution.steps.size(); ++t)
    path.push_back({solution.steps[t][i], solution.headings[t][i]});
  return oriented_path_states(path, dt_s);
}

}  // namespace

Plan parse_lacam_solution(std::string_view text, const std::string& file, const MapRef& map,
                          double dt_s) {
  check_timestep(dt_s, file);
  Solution solution = SolutionReader(text, file, map.grid).read();
  Plan plan;
  plan.map = map;
  // With orientations a quarter turn takes a timestep, as in Kei18's planners.
  plan.model = Model{defaults::kClassicalRadius, 1.0 / dt_s, std::nullopt, std::nullopt,
                     solution.headings.empty() ? 0.0 : dt_s};
  plan.planner = Json{{"imported", "lacam"},
                      {"file", std::filesystem::path(file).filename().string()},
                      {"dt", dt_s}};
  if (!solution.solver.empty()) plan.planner["solver"] = solution.solver;
  const std::size_t count = solution.steps.front().size();
  std::size_t states = 0;
  for (std::size_t i = 0; i < count; ++i) {
    PlanAgent agent;
    agent.id = static_cast<int>(i);
    agent.goal = point_of(solution.goals ? (*solution.goals)[i] : solution.steps.back()[i]);
    if (solution.starts) agent.start = point_of((*solution.starts)[i]);
    agent.states = agent_states(solution, i, dt_s);
    states += agent.states.size();
    if (states > limits::kMaxImportStates) {
      throw InputError(file, "",
                       "the solution becomes more than the limit of " +
                           std::to_string(limits::kMaxImportStates) + " states");
    }
    plan.agents.push_back(std::move(agent));
  }
  return plan;
}

std::optional<std::string> lacam_map_file(std::string_view text) {
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = trim(text.substr(0, end));
    const std::size_t eq = line.find('=');
    if (eq != std::string_view::npos) {
      const std::string_view key = trim(line.substr(0, eq));
      if (key == "solution") break;
      if (key == "map_file") {
        const std::string_view value = trim(line.substr(eq + 1));
        if (value.empty()) return std::nullopt;
        return std::string(value);
      }
    }
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return std::nullopt;
}

Plan read_lacam_solution(const std::filesystem::path& path, const MapRef& map, double dt_s) {
  return parse_lacam_solution(read_text_file(path), path.string(), map, dt_s);
}

}  // namespace mapfkc::import
