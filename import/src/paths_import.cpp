#include "mapfkc/import/paths_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/text_lines.hpp"
#include "mapfkc/import/classical_path.hpp"
#include "mapfkc/import/importer.hpp"

namespace mapfkc::import {
namespace {

/// Walks one line, failing at the column it stopped at.
class LineCursor {
 public:
  explicit LineCursor(const TextLine& line) : line_(line) {}

  void skip_spaces() {
    while (pos_ < text().size() && (text()[pos_] == ' ' || text()[pos_] == '\t')) ++pos_;
  }
  bool done() {
    skip_spaces();
    return pos_ >= text().size();
  }
  bool accept(std::string_view token) {
    skip_spaces();
    if (text().substr(pos_, token.size()) != token) return false;
    pos_ += token.size();
    return true;
  }
  void expect(std::string_view token, const std::string& what) {
    if (!accept(token)) fail("expected " + what);
  }
  int integer(const std::string& field) {
    skip_spaces();
    const std::size_t begin = pos_;
    if (pos_ < text().size() && text()[pos_] == '-') ++pos_;
    while (pos_ < text().size() && text()[pos_] >= '0' && text()[pos_] <= '9') ++pos_;
    return parse_int(line_, text().substr(begin, pos_ - begin), field);
  }
  int column() const { return static_cast<int>(pos_) + 1; }
  [[noreturn]] void fail(const std::string& message) const { line_.fail(column(), message); }

 private:
  std::string_view text() const { return line_.text; }
  const TextLine& line_;
  std::size_t pos_ = 0;
};

std::vector<Cell> read_path(LineCursor& cursor, const Grid& grid, int id) {
  std::vector<Cell> path;
  while (!cursor.done()) {
    const int column = cursor.column();
    cursor.expect("(", "'(' to open a cell (row,column)");
    const int row = cursor.integer("row");
    cursor.expect(",", "',' between row and column");
    const Cell cell{cursor.integer("column"), row};
    cursor.expect(")", "')' to close the cell");
    if (!grid.in_bounds(cell)) {
      cursor.fail("cell (" + std::to_string(row) + "," + std::to_string(cell.x) + ") at column " +
                  std::to_string(column) + " is outside the " + std::to_string(grid.width()) + "x" +
                  std::to_string(grid.height()) + " map");
    }
    if (!path.empty() && std::abs(path.back().x - cell.x) + std::abs(path.back().y - cell.y) > 1) {
      cursor.fail("agent " + std::to_string(id) + " jumps more than one cell between timesteps " +
                  std::to_string(path.size() - 1) + " and " + std::to_string(path.size()));
    }
    path.push_back(cell);
    if (path.size() > limits::kMaxImportStates) cursor.fail("the path is too long");
    if (!cursor.accept("->")) break;
  }
  if (!cursor.done()) cursor.fail("expected '->' between cells");
  if (path.empty()) cursor.fail("agent " + std::to_string(id) + " has no cell");
  return path;
}

Point point_of(Cell c) { return {static_cast<double>(c.x), static_cast<double>(c.y)}; }

}  // namespace

Plan parse_agent_paths(std::string_view text, const std::string& file, const MapRef& map,
                       double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw InputError(file, "", "the timestep duration dt must be a positive number of seconds");
  }
  Plan plan;
  plan.map = map;
  plan.model = Model{defaults::kClassicalRadius, 1.0 / dt_s, std::nullopt, std::nullopt, 0.0};
  plan.planner = Json{{"imported", "paths"},
                      {"file", std::filesystem::path(file).filename().string()},
                      {"dt", dt_s}};
  TextLines lines(text, file);
  std::size_t states = 0;
  std::set<int> seen;
  while (!lines.done()) {
    const TextLine line = lines.next();
    if (trim(line.text).empty()) continue;
    LineCursor cursor(line);
    cursor.expect("Agent", "'Agent N: (row,column)->…'");
    const int id = cursor.integer("agent number");
    if (id < 0) cursor.fail("the agent number must not be negative");
    cursor.expect(":", "':' after the agent number");
    const std::vector<Cell> path = read_path(cursor, map.grid, id);
    states += path.size();
    if (states > limits::kMaxImportStates || plan.agents.size() >= limits::kMaxAgents) {
      line.fail(1, "the plan is larger than the limit");
    }
    if (!seen.insert(id).second) line.fail(1, "agent " + std::to_string(id) + " appears twice");
    PlanAgent agent;
    agent.id = id;
    agent.goal = point_of(path.back());
    agent.states = classical_path_states(path, dt_s);
    plan.agents.push_back(std::move(agent));
  }
  if (plan.agents.empty()) lines.fail_at_end("no 'Agent N: …' line");
  std::sort(plan.agents.begin(), plan.agents.end(),
            [](const PlanAgent& a, const PlanAgent& b) { return a.id < b.id; });
  return plan;
}

Plan read_agent_paths(const std::filesystem::path& path, const MapRef& map, double dt_s) {
  return parse_agent_paths(read_text_file(path), path.string(), map, dt_s);
}

bool looks_like_agent_paths(std::string_view head) {
  return trim(head).rfind("Agent ", 0) == 0 && head.find("->") != std::string_view::npos;
}

}  // namespace mapfkc::import
