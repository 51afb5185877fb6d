#include "mapfkc/bench/bench_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/format/csv_text.hpp"
#include "mapfkc/format/number_text.hpp"

namespace mapfkc::bench {

const std::string_view kBenchCsvHeader =
    "map,agents,instance,seed,mode,heuristic,speed_step,fixed_speed,solved,runtime_s,sum_of_costs,"
    "makespan,expansions,valid,violations";

namespace {

/// `text` as one RFC 4180 field: quoted (quotes doubled) when it holds a
/// comma, a quote or a line break, as it is otherwise.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

/// The modes that run one speed throughout: the fixed-speed baseline, and a
/// fixed-speed plan run by the executor; both carry fixed_speed.
bool is_baseline(const std::string& mode) { return mode == "fixed" || mode == "execute"; }

}  // namespace

std::string format_bench_csv(const std::vector<BenchRow>& rows) {
  std::ostringstream out;
  out << kBenchCsvHeader << '\n';
  // Ten significant digits: a setting such as 0.1234567 reads back as given.
  auto number = [](double v) { return significant_digits(v, 10); };
  for (const BenchRow& r : rows) {
    out << csv_field(r.map) << ',' << r.agents << ',' << r.instance << ',' << r.seed << ','
        << r.mode << ',' << r.heuristic << ',';
    if (r.mode == "kinematic") out << number(r.speed_step);
    out << ',';
    if (is_baseline(r.mode)) out << number(r.fixed_speed);
    out << ',' << (r.solved ? 1 : 0) << ',' << number(r.runtime_s) << ',' << number(r.sum_of_costs)
        << ',' << number(r.makespan) << ',' << r.expansions << ',' << (r.valid ? 1 : 0) << ','
        << r.violations << '\n';
  }
  return out.str();
}

std::string bench_run_label(const BenchRow& row) {
  if (is_baseline(row.mode)) return row.mode + " speed " + message_number(row.fixed_speed, 10);
  return row.mode + " " + row.heuristic + " step " + message_number(row.speed_step, 10);
}

namespace {

constexpr std::size_t kColumns = 15;

[[noreturn]] void fail_at(const std::string& file, std::size_t line, std::size_t column,
                          const std::string& message) {
  throw InputError(file, text_location(line, column), message);
}

// The fields of one record, each with its line and column for error messages.
class CsvRow {
 public:
  CsvRow(CsvRecord fields, const std::string& file) : fields_(std::move(fields)), file_(file) {
    if (fields_.size() != kColumns) {
      fail_at(file_, fields_.front().line, 1,
              "expected " + std::to_string(kColumns) + " comma-separated fields, found " +
                  std::to_string(fields_.size()));
    }
  }

  const std::string& text(std::size_t i) const { return fields_[i].text; }
  std::size_t line() const { return fields_.front().line; }

  [[noreturn]] void fail(std::size_t i, const std::string& message) const {
    fail_at(file_, fields_[i].line, fields_[i].column,
            std::string(column_name(i)) + ": " + message + ", found '" + fields_[i].text + "'");
  }

  template <typename T>
  T integer(std::size_t i) const {
    const std::optional<T> value = read_integer<T>(fields_[i].text);
    if (!value || *value < T{}) fail(i, "expected a non-negative integer");
    return *value;
  }

  double number(std::size_t i) const {
    const std::optional<double> value = read_number(fields_[i].text);
    if (!value || *value < 0) fail(i, "expected a non-negative number");
    return *value;
  }

  bool flag(std::size_t i) const {
    if (fields_[i].text != "0" && fields_[i].text != "1") fail(i, "expected 0 or 1");
    return fields_[i].text == "1";
  }

 private:
  static std::string_view column_name(std::size_t i) {
    std::string_view header = kBenchCsvHeader;
    for (; i > 0; --i) header.remove_prefix(header.find(',') + 1);
    return header.substr(0, header.find(','));
  }

  CsvRecord fields_;
  const std::string& file_;
};

BenchRow parse_row(const CsvRow& f) {
  BenchRow r;
  r.map = f.text(0);
  if (r.map.empty()) f.fail(0, "expected a map file name");
  r.agents = f.integer<int>(1);
  r.instance = f.integer<int>(2);
  r.seed = f.integer<std::uint64_t>(3);
  r.mode = f.text(4);
  r.heuristic = f.text(5);
  if (r.mode == "kinematic") {
    if (r.heuristic != "h1" && r.heuristic != "h2" && r.heuristic != "h3") {
      f.fail(5, "expected h1, h2 or h3 for a kinematic run");
    }
    r.speed_step = f.number(6);
    if (!f.text(7).empty()) f.fail(7, "expected nothing for a kinematic run");
  } else if (is_baseline(r.mode)) {
    if (!r.heuristic.empty()) f.fail(5, "expected nothing for a fixed-speed run");
    if (!f.text(6).empty()) f.fail(6, "expected nothing for a fixed-speed run");
    r.fixed_speed = f.number(7);
  } else {
    f.fail(4, "expected kinematic, fixed or execute");
  }
  r.solved = f.flag(8);
  r.runtime_s = f.number(9);
  r.sum_of_costs = f.number(10);
  r.makespan = f.number(11);
  r.expansions = f.integer<std::uint64_t>(12);
  r.valid = f.flag(13);
  r.violations = f.integer<std::size_t>(14);
  return r;
}

/// The rows of a CSV with the line each begins on.
struct CsvRows {
  std::vector<BenchRow> rows;
  std::vector<int> lines;
};

CsvRows parse_rows(std::string_view text, const std::string& file) {
  if (text.empty()) {
    throw InputError(file, text_location(1), "empty file: expected the bench CSV header");
  }
  const std::size_t end = std::min(text.find('\n'), text.size());
  std::string_view header = text.substr(0, end);
  if (!header.empty() && header.back() == '\r') header.remove_suffix(1);
  if (header != kBenchCsvHeader) {
    fail_at(file, 1, 1, "expected the bench CSV header '" + std::string(kBenchCsvHeader) + "'");
  }
  CsvRecords records(text, file);
  records.next();  // the header, checked above
  CsvRows out;
  while (!records.done()) {
    const CsvRow row(records.next(), file);
    out.rows.push_back(parse_row(row));
    out.lines.push_back(static_cast<int>(row.line()));
  }
  return out;
}

}  // namespace

std::vector<BenchRow> parse_bench_csv(std::string_view text, const std::string& file) {
  return parse_rows(text, file).rows;
}

std::vector<BenchRow> read_bench_csv(const std::filesystem::path& path) {
  return parse_bench_csv(read_text_file(path), path.string());
}

namespace {

/// What a run is, apart from its results: two rows with one key are one run.
using RunKey =
    std::tuple<std::string, int, int, std::uint64_t, std::string, std::string, double, double>;
RunKey run_key(const BenchRow& r) {
  return {r.map, r.agents, r.instance, r.seed, r.mode, r.heuristic, r.speed_step, r.fixed_speed};
}

std::string run_text(const BenchRow& r) {
  return r.map + " instance " + std::to_string(r.instance) + " " + bench_run_label(r);
}

/// The runs one instance makes in a grid, in order: its speed steps x
/// heuristics, its fixed speeds, its executed fixed speeds.
struct InstanceRuns {
  std::vector<std::pair<std::string, double>> kinematic;  // heuristic, step
  std::vector<double> fixed;
  std::vector<double> execute;
  std::string file;  // where this was seen

  friend bool operator==(const InstanceRuns& a, const InstanceRuns& b) {
    return a.kinematic == b.kinematic && a.fixed == b.fixed && a.execute == b.execute;
  }
};

template <typename T>
void add_once(std::vector<T>& list, const T& value) {
  if (std::find(list.begin(), list.end(), value) == list.end()) list.push_back(value);
}

std::string list_text(const std::vector<double>& values) {
  std::string out;
  for (const double v : values) out += (out.empty() ? "" : ",") + message_number(v, 10);
  return out.empty() ? "none" : out;
}
std::string list_text(const std::vector<std::string>& values) {
  std::string out;
  for (const std::string& v : values) out += (out.empty() ? "" : ",") + v;
  return out.empty() ? "none" : out;
}

/// How two instances' runs differ, naming the flag that makes them.
std::string difference(const InstanceRuns& a, const InstanceRuns& b) {
  std::vector<double> steps_a, steps_b;
  std::vector<std::string> heuristics_a, heuristics_b;
  for (const auto& [h, s] : a.kinematic) add_once(steps_a, s), add_once(heuristics_a, h);
  for (const auto& [h, s] : b.kinematic) add_once(steps_b, s), add_once(heuristics_b, h);
  const auto both = [&](const std::string& what, const std::string& x, const std::string& y) {
    return what + " " + x + " in " + a.file + ", " + y + " in " + b.file;
  };
  if (steps_a != steps_b) return both("speed steps", list_text(steps_a), list_text(steps_b));
  if (heuristics_a != heuristics_b)
    return both("heuristics", list_text(heuristics_a), list_text(heuristics_b));
  if (a.fixed != b.fixed) return both("fixed speeds", list_text(a.fixed), list_text(b.fixed));
  if (a.execute != b.execute)
    return both("executed speeds", list_text(a.execute), list_text(b.execute));
  return both("runs per instance",
              std::to_string(a.kinematic.size() + a.fixed.size() + a.execute.size()),
              std::to_string(b.kinematic.size() + b.fixed.size() + b.execute.size()));
}

[[noreturn]] void refuse_mix(const std::string& file, const std::string& what) {
  throw InputError(file, "",
                   "comes from another bench configuration than the CSVs before it (" + what +
                       "); merge the shards of one grid");
}

/// Checks that the CSVs come from one grid, as far as their rows show.
class GridCheck {
 public:
  void add(const std::string& file, const CsvRows& csv) {
    std::vector<InstanceRuns> blocks;
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
      const BenchRow& r = csv.rows[i];
      check_seed(file, r);
      check_agents(file, r);
      check_repeat(file, csv.lines[i], r);
      if (i == 0 || r.map != csv.rows[i - 1].map || r.instance != csv.rows[i - 1].instance)
        blocks.push_back({{}, {}, {}, file});
      if (r.mode == "fixed") {
        blocks.back().fixed.push_back(r.fixed_speed);
      } else if (r.mode == "execute") {
        blocks.back().execute.push_back(r.fixed_speed);
      } else {
        blocks.back().kinematic.emplace_back(r.heuristic, r.speed_step);
      }
    }
    // A shard may begin or end inside an instance; the instances between
    // are whole, and every whole one runs the same settings.
    for (std::size_t b = 1; b + 1 < blocks.size(); ++b) {
      if (!whole_) {
        whole_ = blocks[b];
      } else if (!(*whole_ == blocks[b])) {
        refuse_mix(file, difference(*whole_, blocks[b]));
      }
    }
    pending_.insert(pending_.end(), blocks.begin(), blocks.end());
  }

  /// The runs of the instances cut by a shard's ends, against a whole one.
  void finish() const {
    if (!whole_) return;
    const auto settings = [&] {
      std::vector<double> steps;
      std::vector<std::string> heuristics;
      for (const auto& [h, step] : whole_->kinematic)
        add_once(steps, step), add_once(heuristics, h);
      return "the instances of " + whole_->file + " run speed steps " + list_text(steps) +
             " x heuristics " + list_text(heuristics) + " and fixed speeds " +
             list_text(whole_->fixed) +
             (whole_->execute.empty() ? "" : ", executed " + list_text(whole_->execute));
    };
    for (const InstanceRuns& part : pending_) {
      for (const auto& [h, step] : part.kinematic) {
        if (std::find(whole_->kinematic.begin(), whole_->kinematic.end(), std::pair{h, step}) ==
            whole_->kinematic.end()) {
          refuse_mix(part.file, h + " step " + message_number(step, 10) + " in " + part.file +
                                    "; " + settings());
        }
      }
      for (const double v : part.fixed) {
        if (std::find(whole_->fixed.begin(), whole_->fixed.end(), v) == whole_->fixed.end()) {
          refuse_mix(part.file, "fixed speed " + message_number(v, 10) + " in " + part.file + "; " +
                                    settings());
        }
      }
      for (const double v : part.execute) {
        if (std::find(whole_->execute.begin(), whole_->execute.end(), v) == whole_->execute.end()) {
          refuse_mix(part.file, "executed speed " + message_number(v, 10) + " in " + part.file +
                                    "; " + settings());
        }
      }
    }
  }

 private:
  void check_seed(const std::string& file, const BenchRow& r) {
    const std::uint64_t first = r.seed - static_cast<std::uint64_t>(r.instance);
    if (!seed_) {
      seed_ = {first, file};
    } else if (seed_->first != first) {
      refuse_mix(file, "--seed " + std::to_string(first) + " in " + file + ", --seed " +
                           std::to_string(seed_->first) + " in " + seed_->second);
    }
  }
  void check_agents(const std::string& file, const BenchRow& r) {
    // Across files only: one grid may run two maps of one file name (from
    // two folders) with their own agents.
    const auto [it, added] = agents_.try_emplace(r.map, r.agents, file);
    if (!added && it->second.second != file && it->second.first != r.agents) {
      refuse_mix(file, r.map + " with " + std::to_string(r.agents) + " agents in " + file + ", " +
                           std::to_string(it->second.first) + " in " + it->second.second);
    }
  }
  void check_repeat(const std::string& file, int line, const BenchRow& r) {
    const auto [it, added] = seen_.try_emplace(run_key(r), file, line);
    if (added) return;
    const auto& [other, other_line] = it->second;
    throw InputError(file, text_location(static_cast<std::size_t>(line)),
                     "repeats the run " + run_text(r) + " of " + other + " line " +
                         std::to_string(other_line) +
                         (other == file ? "" : ": the same shard given twice?"));
  }

  std::optional<std::pair<std::uint64_t, std::string>> seed_;  // first seed, its file
  std::map<std::string, std::pair<int, std::string>> agents_;  // per map: agents, file
  std::map<RunKey, std::pair<std::string, int>> seen_;         // per run: file, line
  std::optional<InstanceRuns> whole_;                          // a whole instance's runs
  std::vector<InstanceRuns> pending_;
};

}  // namespace

std::vector<BenchRow> merge_bench_csvs(const std::vector<std::string>& files) {
  for (std::size_t j = 0; j < files.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      std::error_code error;
      if (files[i] == files[j] || std::filesystem::equivalent(files[i], files[j], error)) {
        throw InputError(files[j], "",
                         "is given twice to --merge (also as " + files[i] + "): each shard once");
      }
    }
  }
  GridCheck check;
  std::vector<BenchRow> rows;
  for (const std::string& file : files) {
    const CsvRows csv = parse_rows(read_text_file(file), file);
    check.add(file, csv);
    rows.insert(rows.end(), csv.rows.begin(), csv.rows.end());
  }
  check.finish();
  return rows;
}

}  // namespace mapfkc::bench
