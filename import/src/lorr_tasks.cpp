#include "lorr_tasks.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/number_text.hpp"

namespace mapfkc::import::lorr {
namespace {

constexpr long long kMaxTick = std::numeric_limits<int>::max();

/// Runs of 10 000 agents hold millions of events: values are read from the
/// document directly and a cursor (which spells the JSON path) is made only
/// to fail.
template <class At>
long long integer_at(const Json& v, const At& at, long long min, long long max, const char* what) {
  if (!v.is_number_integer()) {
    // Echo a number (short); name anything else by its type, never its text.
    const std::string found = v.is_number() ? v.dump() : json_type_name(v);
    at().fail(std::string("expected ") + what + " (an integer), found " + found);
  }
  long long x = 0;
  if (v.is_number_unsigned()) {
    const auto u = v.get<unsigned long long>();
    x = u > static_cast<unsigned long long>(max) ? max + 1 : static_cast<long long>(u);
  } else {
    x = v.get<long long>();
  }
  if (x < min || x > max) {
    at().fail(std::string(what) + " must lie between " + std::to_string(min) + " and " +
              std::to_string(max) + ", found " + v.dump());
  }
  return x;
}

const Json& array_at(const JsonCursor& c, std::size_t size) {
  if (!c.value().is_array() || c.value().size() != size)
    c.fail("expected an array of " + std::to_string(size) + " elements");
  return c.value();
}

class Reader {
 public:
  Reader(const JsonCursor& root, std::size_t agents, const Grid& grid)
      : root_(root), agents_(agents), grid_(grid) {}

  int agent(const Json& v, const auto& at, bool none_allowed) const {
    const long long id = integer_at(v, at, none_allowed ? -1 : 0, kMaxTick, "an agent id");
    if (id >= static_cast<long long>(agents_)) {
      at().fail("names agent " + std::to_string(id) + ", teamSize says " + std::to_string(agents_) +
                " agents");
    }
    return static_cast<int>(id);
  }

  Cell errand(const Json& row, const Json& col, const auto& at) const {
    const long long r = integer_at(row, at, 0, kMaxTick, "a row");
    const long long c = integer_at(col, at, 0, kMaxTick, "a column");
    if (!grid_.in_bounds(static_cast<int>(std::min(c, kMaxTick)), static_cast<int>(r))) {
      at().fail("errand (row " + std::to_string(r) + ", column " + std::to_string(c) +
                ") is off the " + std::to_string(grid_.width()) + "x" +
                std::to_string(grid_.height()) + " map");
    }
    return {static_cast<int>(c), static_cast<int>(r)};
  }

  /// The task `v` names: its index in run.tasks.
  std::size_t task(const RunTasks& run, const Json& v, const auto& at) const {
    const int id = static_cast<int>(integer_at(v, at, 0, kMaxTick, "a task id"));
    const auto index = run.index_of(id);
    if (!index)
      at().fail("names task " + std::to_string(id) + ", which the file's tasks do not list");
    return *index;
  }

  void read_tasks(RunTasks& run, TaskLayout layout) const {
    const auto list = root_.find("tasks");
    if (!list) return;
    const std::size_t n = list->array_size();
    run.tasks.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const JsonCursor item = (*list)[i];
      RunTask task;
      if (layout == TaskLayout::y2023) {
        const Json& t = array_at(item, 3);
        task.id = static_cast<int>(integer_at(
            t[0], [&] { return item[0]; }, 0, kMaxTick, "a task id"));
        task.errands.push_back({errand(t[1], t[2], [&] { return item; }), std::nullopt});
      } else {
        const Json& t = array_at(item, 3);
        task.id = static_cast<int>(integer_at(
            t[0], [&] { return item[0]; }, 0, kMaxTick, "a task id"));
        task.release_tick = integer_at(
            t[1], [&] { return item[1]; }, 0, kMaxTick, "a release tick");
        const JsonCursor cells = item[2];
        const std::size_t m = cells.array_size(2);
        if (m % 2 != 0) cells.fail("expected [row, column, row, column, …]: an even count");
        task.errands.reserve(m / 2);
        for (std::size_t k = 0; k < m; k += 2) {
          task.errands.push_back(
              {errand(cells.value()[k], cells.value()[k + 1], [&] { return cells[k]; }),
               std::nullopt});
        }
      }
      run.tasks.push_back(std::move(task));
    }
    std::stable_sort(run.tasks.begin(), run.tasks.end(),
                     [](const RunTask& a, const RunTask& b) { return a.id < b.id; });
    for (std::size_t i = 1; i < run.tasks.size(); ++i) {
      if (run.tasks[i].id == run.tasks[i - 1].id)
        list->fail("task " + std::to_string(run.tasks[i].id) + " is listed twice");
    }
  }

  /// 2024 and 2026: [tick, agent, task, errands done].
  void read_events(RunTasks& run) const {
    const auto list = root_.find("events");
    if (!list) return;
    const std::size_t n = list->array_size();
    run.events.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto item = [&] { return (*list)[i]; };
      const Json& e = list->value()[i];
      if (!e.is_array() || e.size() != 4) item().fail("expected [tick, agent, task, errands done]");
      TaskEvent ev;
      ev.tick = integer_at(
          e[0], [&] { return item()[0]; }, 0, kMaxTick, "a tick");
      ev.agent = agent(
          e[1], [&] { return item()[1]; }, false);
      const std::size_t t = task(run, e[2], [&] { return item()[2]; });
      ev.task = run.tasks[t].id;
      const auto errands = static_cast<long long>(run.tasks[t].errands.size());
      ev.errands_done = static_cast<int>(integer_at(
          e[3], [&] { return item()[3]; }, 1, kMaxTick, "an errand count"));
      if (ev.errands_done > errands) {
        item()[3].fail("names errand " + std::to_string(ev.errands_done) + " of task " +
                       std::to_string(ev.task) + ", which has " + std::to_string(errands));
      }
      Errand& reached = run.tasks[t].errands[static_cast<std::size_t>(ev.errands_done - 1)];
      if (!reached.reached_tick) reached.reached_tick = ev.tick;
      if (ev.errands_done == errands && !run.tasks[t].finish_tick)
        run.tasks[t].finish_tick = ev.tick;
      run.events.push_back(ev);
    }
  }

  /// The array `field` holding one entry per agent (`what` names the
  /// entries in the message when the count differs), or nullopt when absent.
  std::optional<JsonCursor> per_agent(const char* field, const char* what) const {
    auto list = root_.find(field);
    if (list && list->array_size() != agents_) {
      list->fail("teamSize says " + std::to_string(agents_) + " agents, the file has " +
                 std::to_string(list->array_size()) + " " + what);
    }
    return list;
  }

  /// 2023: per agent, [task, tick, "assigned" | "finished"]; the holdings
  /// are the assignments, each up to its finish or the agent's next one.
  void read_events_2023(RunTasks& run) const {
    const auto list = per_agent("events", "event lists");
    if (!list) return;
    for (std::size_t a = 0; a < agents_; ++a) {
      const JsonCursor mine = (*list)[a];
      const std::size_t n = mine.array_size();
      constexpr std::size_t kNone = static_cast<std::size_t>(-1);
      std::size_t open = kNone;  // the holding in progress: its task's index
      for (std::size_t i = 0; i < n; ++i) {
        const JsonCursor item = mine[i];
        const Json& e = array_at(item, 3);
        TaskEvent ev;
        ev.agent = static_cast<int>(a);
        const std::size_t t = task(run, e[0], [&] { return item[0]; });
        ev.task = run.tasks[t].id;
        ev.tick = integer_at(
            e[1], [&] { return item[1]; }, 0, kMaxTick, "a tick");
        const std::string kind = item[2].string();
        RunTask& held = run.tasks[t];
        if (kind == "assigned") {
          ev.errands_done = 0;
          if (open != kNone) run.tasks[open].holdings.back().to_tick = ev.tick;
          if (held.holdings.empty()) held.release_tick = ev.tick;  // 2023 gives no release
          held.holdings.push_back({ev.agent, ev.tick, std::nullopt});
          open = t;
        } else if (kind == "finished") {
          ev.errands_done = 1;
          if (!held.errands[0].reached_tick) held.errands[0].reached_tick = ev.tick;
          if (!held.finish_tick) held.finish_tick = ev.tick;
          if (open == t) {
            run.tasks[t].holdings.back().to_tick = ev.tick;
            open = kNone;
          }
        } else {
          item[2].fail("expected \"assigned\" or \"finished\", found \"" + kind + "\"");
        }
        run.events.push_back(ev);
      }
    }
  }

  /// 2024 and 2026: per agent "tick:task,tick:task,…" (task −1: none).
  void read_schedules(RunTasks& run) const {
    const auto list = per_agent("actualSchedule", "schedules");
    if (!list) return;
    for (std::size_t a = 0; a < agents_; ++a) {
      const JsonCursor item = (*list)[a];
      const std::string text = item.string();
      std::vector<std::pair<long long, int>> entries;  // tick, task index or −1
      std::size_t pos = 0;
      auto number = [&](bool negative_ok) {
        const std::size_t begin = pos;
        if (negative_ok && pos < text.size() && text[pos] == '-') ++pos;
        const std::size_t digits = pos;
        while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9') ++pos;
        if (pos == digits)
          item.fail("character " + std::to_string(begin + 1) + ": expected tick:task entries");
        const std::optional<long long> v =
            read_integer<long long>(std::string_view(text).substr(begin, pos - begin));
        if (!v || *v > kMaxTick || *v < -kMaxTick)  // a digit run: refused only as too large
          item.fail("character " + std::to_string(begin + 1) + ": too large");
        return *v;
      };
      while (pos < text.size()) {
        const std::size_t begin = pos;
        const long long tick = number(false);
        if (pos >= text.size() || text[pos] != ':')
          item.fail("character " + std::to_string(pos + 1) + ": expected ':' after a tick");
        ++pos;
        const long long id = number(true);
        int index = -1;
        if (id != -1) {
          const auto found = id >= 0 ? run.index_of(static_cast<int>(id)) : std::nullopt;
          if (!found) {
            item.fail("character " + std::to_string(begin + 1) + ": names task " +
                      std::to_string(id) + ", which the file's tasks do not list");
          }
          index = static_cast<int>(*found);
        }
        if (!entries.empty() && tick < entries.back().first)
          item.fail("character " + std::to_string(begin + 1) + ": entries out of time order");
        entries.emplace_back(tick, index);
        if (pos < text.size()) {
          if (text[pos] != ',')
            item.fail("character " + std::to_string(pos + 1) + ": expected ','");
          ++pos;
        }
      }
      for (std::size_t j = 0; j < entries.size(); ++j) {
        if (entries[j].second < 0) continue;
        std::optional<long long> to;
        if (j + 1 < entries.size()) to = entries[j + 1].first - 1;
        if (to && *to < entries[j].first) continue;  // replaced at the tick it was given
        run.tasks[static_cast<std::size_t>(entries[j].second)].holdings.push_back(
            {static_cast<int>(a), entries[j].first, to});
      }
    }
    for (RunTask& t : run.tasks) {
      std::stable_sort(
          t.holdings.begin(), t.holdings.end(),
          [](const TaskHolding& x, const TaskHolding& y) { return x.from_tick < y.from_tick; });
    }
  }

  /// "errors" [agent, agent, tick, message] and "scheduleErrors"
  /// [task, agent, agent, tick, message]; agent −1 is none.
  void read_errors(RunTasks& run, const char* field, SourceError::Kind kind) const {
    const auto list = root_.find(field);
    if (!list) return;
    const std::size_t n = list->array_size();
    const std::size_t first = kind == SourceError::Kind::schedule ? 1 : 0;
    for (std::size_t i = 0; i < n; ++i) {
      const JsonCursor item = (*list)[i];
      const Json& e = array_at(item, first + 4);
      SourceError error;
      error.kind = kind;
      if (first == 1) {
        const long long task = integer_at(
            e[0], [&] { return item[0]; }, -1, kMaxTick, "a task id");
        if (task >= 0) error.task = static_cast<int>(task);
      }
      for (std::size_t k = first; k < first + 2; ++k) {
        const int id = agent(
            e[k], [&] { return item[k]; }, true);
        if (id >= 0) error.agents.push_back(id);
      }
      error.tick = integer_at(
          e[first + 2], [&] { return item[first + 2]; }, -1, kMaxTick, "a tick");
      error.message = item[first + 3].string();
      run.errors.push_back(std::move(error));
    }
  }

 private:
  const JsonCursor& root_;
  std::size_t agents_;
  const Grid& grid_;
};

}  // namespace

RunTasks read_run_tasks(const JsonCursor& root, TaskLayout layout, std::size_t agents,
                        const Grid& grid, double tick_s) {
  RunTasks run;
  run.tick_s = tick_s;
  const Reader reader(root, agents, grid);
  reader.read_tasks(run, layout);
  if (layout == TaskLayout::y2023) {
    reader.read_events_2023(run);
  } else {
    reader.read_schedules(run);
    reader.read_events(run);
  }
  if (auto n = root.find("numTaskFinished")) {
    run.reported_finished = integer_at(
        n->value(), [&] { return *n; }, 0, kMaxTick, "a count");
  }
  if (auto m = root.find("makespan")) {
    run.last_tick = integer_at(
        m->value(), [&] { return *m; }, 0, kMaxTick, "a tick");
  }
  reader.read_errors(run, "errors", SourceError::Kind::motion);
  reader.read_errors(run, "scheduleErrors", SourceError::Kind::schedule);
  return run;
}

}  // namespace mapfkc::import::lorr
