// `mapfkc diff GOLDEN NEW`: what changed between two verdicts, for golden
// files in CI (README, "Golden files"). Each side is a mapfkc.report, or a
// plan judged here with the same flags; violations are matched by type,
// agents and time, and the change in counts, sum of costs and makespan is
// printed. Exit 1 when a violation of a --fail-on class appeared.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "junit_report.hpp"
#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/validator/report_text.hpp"
#include "mapfkc/validator/validator.hpp"

namespace mapfkc::cli {
namespace {

struct DiffFlags {
  std::string golden;
  std::string fresh;
  std::vector<std::string> fail_on;
  std::string junit;
  double tolerance = 1e-6;
  std::size_t listed_per_type = 0;  // a plan judged here lists every violation
  ModelFlags model;
};

/// A report as it is, or the verdict on a plan with the diff's flags.
Report verdict_of(const std::string& file, const DiffFlags& f) {
  const std::string head = read_file_head(file, 4096);
  if (head.find("\"mapfkc.report\"") != std::string::npos) {
    if (f.model.any())
      throw InputError(file, "",
                       "a report has the limits it was judged by: the model flags "
                       "apply to plans only");
    return read_report(file);
  }
  validator::ValidatorOptions o = validator_options(f.model, f.tolerance);
  o.listed_per_type = f.listed_per_type;
  return validator::validate(read_plan(file), o);
}

/// The same fault: its type and agents, and its time within `tolerance`.
bool same_violation(const Violation& a, const Violation& b, double tolerance) {
  return a.type == b.type && a.agents == b.agents && std::abs(a.t - b.t) <= tolerance;
}

struct Changes {
  std::vector<const Violation*> appeared;     // in NEW, matched by none of GOLDEN
  std::vector<const Violation*> disappeared;  // in GOLDEN, matched by none of NEW
};

/// Each violation matched at most once, in the reports' order (time, type,
/// agents): the first unmatched one of the other side that is the same.
Changes compare(const Report& golden, const Report& fresh, double tolerance) {
  Changes changes;
  std::vector<bool> used(golden.violations.size(), false);
  for (const Violation& v : fresh.violations) {
    bool matched = false;
    for (std::size_t i = 0; i < golden.violations.size() && !matched; ++i) {
      if (used[i] || !same_violation(golden.violations[i], v, tolerance)) continue;
      used[i] = true;
      matched = true;
    }
    if (!matched) changes.appeared.push_back(&v);
  }
  for (std::size_t i = 0; i < golden.violations.size(); ++i)
    if (!used[i]) changes.disappeared.push_back(&golden.violations[i]);
  return changes;
}

std::string number(double value) { return fixed_decimals(value, 3); }

std::string signed_change(double before, double after) {
  const double change = after - before;
  return (change > 0 ? "+" : "") + number(change);
}

/// "sum of costs 120.000 -> 121.500 s (+1.500)", or why it cannot be said.
std::string cost_line(const char* what, const std::optional<double>& before,
                      const std::optional<double>& after) {
  if (!before || !after)
    return std::string(what) + ": not in " + (!before ? "GOLDEN" : "NEW") +
           " (a report written before reports had it)";
  return std::string(what) + " " + number(*before) + " -> " + number(*after) + " s (" +
         signed_change(*before, *after) + ")";
}

int run_diff(const DiffFlags& f) {
  if (!f.junit.empty()) check_output_path(f.junit);
  const Report golden = verdict_of(f.golden, f);
  const Report fresh = verdict_of(f.fresh, f);
  const double tolerance = std::max({f.tolerance, golden.limits.tolerance, fresh.limits.tolerance});
  const Changes changes = compare(golden, fresh, tolerance);
  for (const Violation* v : changes.appeared)
    std::cout << "appeared: " << validator::violation_line(*v) << "\n";
  for (const Violation* v : changes.disappeared)
    std::cout << "disappeared: " << validator::violation_line(*v) << "\n";
  const ClassCounts before = golden.counts_by_class();
  const ClassCounts after = fresh.counts_by_class();
  std::cout << "by class:";
  for (const ViolationClass klass : kViolationClasses) {
    const auto k = static_cast<std::size_t>(klass);
    const long long change = static_cast<long long>(after[k]) - static_cast<long long>(before[k]);
    std::cout << (k ? ", " : " ") << name_of(klass) << " " << before[k] << " -> " << after[k]
              << (change == 0
                      ? ""
                      : " (" + std::string(change > 0 ? "+" : "") + std::to_string(change) + ")");
  }
  std::cout << "\n"
            << cost_line("sum of costs", golden.sum_of_costs_s, fresh.sum_of_costs_s) << "; "
            << cost_line("makespan", golden.makespan_s, fresh.makespan_s) << "\n";
  // What appeared, as a report of its own: the gate and the JUnit failures.
  Report appeared;
  appeared.limits = fresh.limits;
  appeared.agents = fresh.agents;
  appeared.states = fresh.states;
  for (const Violation* v : changes.appeared) appeared.violations.push_back(*v);
  appeared.valid = appeared.violations.empty();
  const ClassCounts failing = failing_classes(f.fail_on);
  const bool fails = fails_gate(appeared, failing);
  std::cout << changes.appeared.size() << " appeared, " << changes.disappeared.size()
            << " disappeared; " << (fails ? "fails" : "passes") << " the gate\n";
  if (!f.junit.empty()) {
    JunitOptions o;
    o.failing = failing;
    write_text_file_atomic(f.junit, format_junit({JunitCase{f.fresh, appeared, ""}}, o));
  }
  return fails ? 1 : 0;
}

}  // namespace

void add_diff_command(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<DiffFlags>();
  CLI::App* cmd = app.add_subcommand(
      "diff",
      "What changed between a golden verdict and a new one: the violations that appeared\n"
      "and disappeared (matched by type, agents and time within the tolerance), the change\n"
      "in the counts per class, in the sum of costs and in the makespan. Each file is a\n"
      "mapfkc.report, or a plan judged here with the flags given. Exit 0 when nothing of a\n"
      "failing class appeared, 1 when something did, 2 bad input.\n"
      "  mapfkc diff GOLDEN.json NEW.json [--fail-on contact] [--junit results.xml]");
  cmd->add_option("golden", flags->golden, "The golden report or plan")->required();
  cmd->add_option("new", flags->fresh, "The new report or plan")->required();
  cmd->add_option("--fail-on", flags->fail_on,
                  "Exit 1 (and JUnit failures) only when violations of these classes appeared:\n"
                  "contact, limit, consistency, task; comma-separated. Default: every class")
      ->delimiter(',')
      ->check(CLI::IsMember({"contact", "limit", "consistency", "task"}));
  cmd->add_option("--junit", flags->junit,
                  "Also write JUnit XML: one testcase (NEW), a failure per class of the\n"
                  "violations that appeared");
  add_number_option(*cmd, "--tolerance", flags->tolerance,
                    "Judging plans, and matching times: the larger of this and the reports' own")
      ->check(non_negative_number())
      ->capture_default_str();
  flags->model.add_to(*cmd);
  cmd->callback([flags, &exit_code] { exit_code = run_diff(*flags); });
}

}  // namespace mapfkc::cli
