#include "mapfkc/import/tracker_import.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <optional>

#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/csv_text.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/format/text_lines.hpp"
#include "mapfkc/import/classical_path.hpp"
#include "mapfkc/import/importer.hpp"

namespace mapfkc::import {
namespace {

/// Each move becomes at most four states (a stop, a turn, a start, an arrival).
constexpr long long kMaxMoves = static_cast<long long>(limits::kMaxImportStates / 4);

/// Fails at a byte offset of the text, "line L, column C".
class Locator {
 public:
  Locator(std::string_view text, const std::string& file) : text_(text), file_(file) {}
  [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
    throw InputError(file_, text_location_at(text_, offset), message);
  }

 private:
  std::string_view text_;
  const std::string& file_;
};

/// Every record of a CSV text, blank lines at its end left out.
std::vector<CsvRecord> read_csv(std::string_view text, const std::string& file) {
  CsvRecords records(text, file);
  std::vector<CsvRecord> rows;
  while (!records.done()) rows.push_back(records.next());
  return rows;
}

struct Motions {
  std::vector<std::vector<char>> agents;  // one move letter per timestep
};

/// One agent per line, "5r2d3w" (a count applies to the letter after it).
Motions decode_plan(std::string_view text, std::size_t base, const Locator& where) {
  Motions m;
  std::vector<char> current;
  bool line_has_moves = false;
  long long total = 0;
  long long count = -1;
  std::size_t count_at = 0;
  auto end_line = [&] {
    if (count >= 0)
      where.fail(base + count_at, "a count must be followed by a move u, d, l, r or w");
    if (line_has_moves) m.agents.push_back(std::move(current));
    current.clear();
    line_has_moves = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      end_line();
      continue;
    }
    if (c == '\r' || c == ' ' || c == '\t') continue;
    if (std::isdigit(static_cast<unsigned char>(c))) {
      // A count split by a space ("1 2u") is two counts, the first without its move.
      if (count >= 0)
        where.fail(base + count_at, "a count must be followed by a move u, d, l, r or w");
      count_at = i;
      std::size_t end = i;
      while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
      const std::optional<long long> n = read_integer<long long>(text.substr(i, end - i));
      if (!n || *n > kMaxMoves)  // a digit run: refused only when out of range
        where.fail(base + count_at,
                   "the count is larger than the limit of " + std::to_string(kMaxMoves) + " moves");
      count = *n;
      i = end - 1;
      continue;
    }
    const char move = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (move != 'u' && move != 'd' && move != 'l' && move != 'r' && move != 'w') {
      where.fail(base + i, std::string("expected a move u, d, l, r or w, found '") + c + "'");
    }
    const long long n = count < 0 ? 1 : count;
    if (count == 0) where.fail(base + count_at, "a count must be positive");
    total += n;
    if (total > kMaxMoves)
      where.fail(base + i, "the plan has more than " + std::to_string(kMaxMoves) +
                               " moves, which could become more than the limit of " +
                               std::to_string(limits::kMaxImportStates) + " states");
    current.insert(current.end(), static_cast<std::size_t>(n), move);
    line_has_moves = true;
    count = -1;
  }
  end_line();
  return m;
}

std::optional<std::size_t> column_index(const CsvRecord& header, std::string_view name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i].text == name) return i;
  return std::nullopt;
}

/// ("random", 1) from "random-32-32-20-random-1.scen".
std::pair<std::string, std::string> scen_type_and_id(const std::string& scen_name) {
  std::string stem = std::filesystem::path(scen_name).stem().string();
  const std::size_t last = stem.rfind('-');
  if (last == std::string::npos) return {};
  const std::size_t before = stem.rfind('-', last - 1);
  if (before == std::string::npos || last == 0) return {};
  return {stem.substr(before + 1, last - before - 1), stem.substr(last + 1)};
}

struct ChosenPlan {
  std::size_t offset = 0;
  std::string text;
  std::optional<int> agents;  // the CSV's agents column
};

ChosenPlan choose_row(const std::vector<CsvRecord>& rows, const Locator& where,
                      const TrackerSelection& select) {
  const CsvRecord& header = rows.front();
  auto plan_col = column_index(header, "solution_plan");
  if (!plan_col) plan_col = column_index(header, "path");
  if (!plan_col) where.fail(header.front().offset, "the CSV has no solution_plan (or path) column");
  const auto agents_col = column_index(header, "agents");
  const auto type_col = column_index(header, "scen_type");
  const auto id_col = column_index(header, "type_id");
  const auto [scen_type, type_id] = scen_type_and_id(select.scen_name);
  std::vector<const CsvRecord*> matches;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const CsvRecord& row = rows[r];
    if (row.size() != header.size()) {
      where.fail(row.front().offset, "row has " + std::to_string(row.size()) +
                                         " fields, the header has " +
                                         std::to_string(header.size()));
    }
    if (select.agents && agents_col && row[*agents_col].text != std::to_string(*select.agents))
      continue;
    if (type_col && id_col && !scen_type.empty() &&
        (row[*type_col].text != scen_type || row[*id_col].text != type_id))
      continue;
    matches.push_back(&row);
  }
  if (matches.size() != 1) {
    where.fail(header.front().offset,
               std::to_string(matches.size()) + " of the CSV's " + std::to_string(rows.size() - 1) +
                   " rows match the scenario" + (select.agents ? " and --scen-agents" : "") +
                   "; name the row with --scen (its file name gives scen_type and type_id) and "
                   "--scen-agents N");
  }
  const CsvRecord& row = *matches.front();
  ChosenPlan chosen{row[*plan_col].offset, row[*plan_col].text, std::nullopt};
  if (agents_col) {
    const std::string& a = row[*agents_col].text;
    const auto count = a.size() <= 6 ? read_integer<std::uint32_t>(a) : std::nullopt;
    if (!count)
      where.fail(row[*agents_col].offset, "agents must be a positive integer, found '" + a + "'");
    chosen.agents = static_cast<int>(*count);
  }
  return chosen;
}

/// Tracker's `u` is row + 1: its server swaps u and d between what a user
/// submits and what its validator (u: y − 1) reads (mapf-tracker
/// submissionRequestValidatorWorker.ts), and PlanViz's tracker_transfer.py
/// swaps U and D too.
Cell step(Cell c, char move) {
  switch (move) {
    case 'u':
      return {c.x, c.y + 1};
    case 'd':
      return {c.x, c.y - 1};
    case 'l':
      return {c.x - 1, c.y};
    case 'r':
      return {c.x + 1, c.y};
    default:
      return c;
  }
}

}  // namespace

Plan parse_tracker_solution(std::string_view text, const std::string& file, const MapRef& map,
                            const std::vector<ScenEntry>& scen, const TrackerSelection& select,
                            double dt_s) {
  check_timestep(dt_s, file);
  text = without_utf8_bom(text);  // PlanViz commits its Tracker CSV with one
  const Locator where(text, file);
  ChosenPlan chosen{0, std::string(text), std::nullopt};
  const std::size_t first_line_end = std::min(text.find('\n'), text.size());
  if (text.substr(0, first_line_end).find(',') != std::string_view::npos) {
    const std::vector<CsvRecord> rows = read_csv(text, file);
    if (rows.size() < 2) where.fail(0, "the CSV has a header but no rows");
    chosen = choose_row(rows, where, select);
  }
  const Motions motions = decode_plan(chosen.text, chosen.offset, where);
  const std::size_t n = motions.agents.size();
  if (n == 0) where.fail(chosen.offset, "the solution plan has no agents");
  if (chosen.agents && static_cast<std::size_t>(*chosen.agents) != n) {
    where.fail(chosen.offset, "the plan has " + std::to_string(n) +
                                  " agents, its agents column says " +
                                  std::to_string(*chosen.agents));
  }
  if (select.agents && static_cast<std::size_t>(*select.agents) != n) {
    where.fail(chosen.offset, "the plan has " + std::to_string(n) + " agents, --scen-agents says " +
                                  std::to_string(*select.agents));
  }
  if (scen.size() < n) {
    where.fail(chosen.offset, "the plan has " + std::to_string(n) + " agents, the scenario only " +
                                  std::to_string(scen.size()));
  }
  Plan plan;
  plan.map = map;
  plan.model = Model{defaults::kClassicalRadius, 1.0 / dt_s, std::nullopt, std::nullopt, 0.0};
  plan.planner = Json{{"imported", "tracker"},
                      {"file", std::filesystem::path(file).filename().string()},
                      {"scen", std::filesystem::path(select.scen_name).filename().string()},
                      {"dt", dt_s}};
  for (std::size_t i = 0; i < n; ++i) {
    const ScenEntry& e = scen[i];
    if (e.map_width != map.grid.width() || e.map_height != map.grid.height()) {
      throw InputError(select.scen_name, text_location(static_cast<std::size_t>(e.line)),
                       "the scenario is for a " + std::to_string(e.map_width) + "x" +
                           std::to_string(e.map_height) + " map, --map is " +
                           std::to_string(map.grid.width()) + "x" +
                           std::to_string(map.grid.height()));
    }
    if (!map.grid.in_bounds(e.start) || !map.grid.in_bounds(e.goal)) {
      where.fail(chosen.offset, "scenario entry " + std::to_string(i) + " lies outside the " +
                                    std::to_string(map.grid.width()) + "x" +
                                    std::to_string(map.grid.height()) + " map");
    }
    std::vector<Cell> path{e.start};
    for (char move : motions.agents[i]) path.push_back(step(path.back(), move));
    PlanAgent agent;
    agent.id = static_cast<int>(i);
    agent.start = Point{static_cast<double>(e.start.x), static_cast<double>(e.start.y)};
    agent.goal = Point{static_cast<double>(e.goal.x), static_cast<double>(e.goal.y)};
    agent.states = classical_path_states(path, dt_s);
    plan.agents.push_back(std::move(agent));
  }
  return plan;
}

Plan read_tracker_solution(const std::filesystem::path& path, const MapRef& map,
                           const std::filesystem::path& scen, std::optional<int> agents,
                           double dt_s) {
  return parse_tracker_solution(read_text_file(path), path.string(), map, read_scen(scen),
                                {agents, scen.filename().string()}, dt_s);
}

bool tracker_recognises(std::string_view head) {
  if (head.find("solution_plan") != std::string_view::npos) return true;
  if (head.rfind("\"agents\",", 0) == 0 && head.find("\"path\"") != std::string_view::npos)
    return true;
  bool letters = false;
  for (char c : head) {
    if (c == 'u' || c == 'd' || c == 'l' || c == 'r' || c == 'w') {
      letters = true;
    } else if (!std::isdigit(static_cast<unsigned char>(c)) && c != '\n' && c != '\r' && c != ' ') {
      return false;
    }
  }
  return letters;
}

}  // namespace mapfkc::import
