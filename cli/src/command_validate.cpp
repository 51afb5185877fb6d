// `mapfkc validate`: the independent feasibility check of a plan — ours or,
// imported, another planner's (import_flags.hpp) — with a human summary or the
// mapfkc.report JSON (formats.md, "Validation report", "Exit codes").
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_common.hpp"
#include "commands.hpp"
#include "import_flags.hpp"
#include "junit_report.hpp"
#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/validator/report_text.hpp"
#include "mapfkc/validator/validator.hpp"

namespace mapfkc::cli {
namespace {

struct ValidateFlags {
  std::vector<std::string> inputs;
  ImportFlags import;
  std::string report;
  std::string format = "text";
  double tolerance = 1e-6;
  std::size_t listed_per_type = validator::ValidatorOptions{}.listed_per_type;
  bool summary = false;
  std::string junit;
  std::vector<std::string> fail_on;  // class names; empty = every class
  ModelFlags model;
};

/// Which classes make the exit code 1 (and are <failure>s in --junit).
JunitOptions junit_options(const ValidateFlags& f) {
  JunitOptions o;
  o.failing = failing_classes(f.fail_on);
  return o;
}

/// 1 when the report has a violation of a failing class, else 0.
int exit_code_of(const Report& report, const JunitOptions& o) {
  return fails_gate(report, o.failing) ? 1 : 0;
}

void write_junit(const ValidateFlags& f, const std::vector<JunitCase>& cases) {
  if (!f.junit.empty()) write_text_file_atomic(f.junit, format_junit(cases, junit_options(f)));
}

validator::ValidatorOptions options_from(const ValidateFlags& f) {
  validator::ValidatorOptions o = validator_options(f.model, f.tolerance);
  o.listed_per_type = f.listed_per_type;
  return o;
}

/// Which classes fail the gate, for the verdict lines and the summary.
std::string gate_name(const ValidateFlags& f) {
  if (f.fail_on.empty()) return "every class";
  std::string names = "--fail-on ";
  for (std::size_t i = 0; i < f.fail_on.size(); ++i) names += (i ? "," : "") + f.fail_on[i];
  return names;
}

int validate_one(const ValidateFlags& f) {
  if (!f.junit.empty()) check_output_path(f.junit);
  const std::string& input = f.inputs.front();
  std::optional<Report> judged;
  try {
    judged = validator::validate(f.import.load(input), options_from(f));
  } catch (const InputError& e) {
    // CI reads the XML whatever happened: one plan or many, it is written.
    write_junit(f, {JunitCase{input, std::nullopt, e.what()}});
    throw;
  }
  const Report& report = *judged;
  if (!f.report.empty()) write_report(report, f.report);
  write_junit(f, {JunitCase{input, report, ""}});
  if (f.format == "json") {
    std::cout << format_report(report);
  } else {
    std::cout << validator::report_text(report, {.summary_only = f.summary});
    const int code = exit_code_of(report, junit_options(f));
    if (!report.valid && !f.fail_on.empty())
      std::cout << (code ? "fails" : "passes") << " the gate (" << gate_name(f) << ")\n";
  }
  return exit_code_of(report, junit_options(f));
}

/// Several plans: one verdict line each ("FILE: feasible: …; passes the
/// gate"), a malformed one reported on stderr and the others still judged,
/// then a summary naming the plans that failed the gate. Exit 2 if any is
/// malformed, else 1 if any fails the gate. With --import, each file is of
/// that format (auto: recognised one by one).
int validate_many(const ValidateFlags& f) {
  const std::string found = "takes one plan, found " + std::to_string(f.inputs.size());
  if (!f.report.empty()) throw InputError("--report", "", found);
  if (f.format == "json") throw InputError("--format json", "", found);
  if (!f.junit.empty()) check_output_path(f.junit);
  int exit_code = 0;
  std::vector<JunitCase> cases;
  std::vector<std::string> failing;
  std::vector<std::string> unreadable;
  for (const std::string& input : f.inputs) {
    // A file name can hold a newline or a terminal escape: shown as the
    // error messages show it, it cannot forge another plan's line.
    const std::string name = printable(input, 200);
    try {
      const Report report = validator::validate(f.import.load(input), options_from(f));
      const int code = exit_code_of(report, junit_options(f));
      std::cout << name << ": " << validator::verdict_line(report) << "; "
                << (code ? "fails" : "passes") << " the gate" << std::endl;
      if (code) failing.push_back(name);
      exit_code = std::max(exit_code, code);
      cases.push_back({input, report, ""});
    } catch (const InputError& e) {
      std::cout << std::flush;
      std::cerr << "mapfkc: error: " << e.what() << std::endl;
      exit_code = 2;
      unreadable.push_back(name);
      cases.push_back({input, std::nullopt, e.what()});
    }
  }
  std::cout << f.inputs.size() << " plans; " << failing.size() << " "
            << (failing.size() == 1 ? "fails" : "fail") << " the gate (" << gate_name(f) << ")";
  for (std::size_t i = 0; i < failing.size(); ++i) std::cout << (i ? ", " : ": ") << failing[i];
  if (!unreadable.empty()) {
    std::cout << "; " << unreadable.size() << " could not be read";
    for (std::size_t i = 0; i < unreadable.size(); ++i)
      std::cout << (i ? ", " : ": ") << unreadable[i];
  }
  std::cout << "\n";
  write_junit(f, cases);
  return exit_code;
}

}  // namespace

void add_validate_command(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<ValidateFlags>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Check a plan for feasibility in continuous time: speed, acceleration, turning,\n"
      "consistency of every segment, start and goal, obstacles, the map's border and\n"
      "collisions between agents. Exit 0 feasible, 1 infeasible (only for the\n"
      "classes --fail-on names, when given), 2 bad input.\n"
      "  mapfkc validate PLAN.json [--report R.json] [--format text|json] [--summary]\n"
      "  mapfkc validate A.json B.json … --junit results.xml [--fail-on contact]\n"
      "  mapfkc validate A.json B.json …   (one verdict line each, saying whether it\n"
      "                                     fails the gate, then which plans did; exit 2\n"
      "                                     if any is malformed, else 1 if any fails)\n"
      "  mapfkc validate --import KIND|auto FILE… [--map FILE.map] [--dt S] [--a-max A …]");
  cmd->add_option("input", flags->inputs,
                  "The plan (mapfkc.plan JSON), or several: one verdict line each; with\n"
                  "--import, the foreign solution files (each of that format; auto: each\n"
                  "recognised)")
      ->required();
  flags->import.add_to(*cmd);
  cmd->add_option("--report", flags->report,
                  "Also write the mapfkc.report JSON to this file (written whole or not at all)");
  cmd->add_option(
         "--format", flags->format,
         "What to print: text (one line per violation, then the verdict) or json (the report)")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  cmd->add_flag("--summary", flags->summary,
                "Text: print only the counts per type and class, the agents with most\n"
                "violations and the verdict, not one line per violation");
  cmd->add_option("--junit", flags->junit,
                  "Also write the verdicts as JUnit XML (one testcase per plan, a failure per\n"
                  "violation class, an error for a plan that cannot be read) for CI servers");
  cmd->add_option("--fail-on", flags->fail_on,
                  "Exit 1 (and JUnit failures) only for violations of these classes:\n"
                  "contact (collision, obstacle, out_of_bounds), limit (speed, acceleration,\n"
                  "deceleration, turn_rate), task (task_*: a lifelong run's tasks against its\n"
                  "motion), consistency (the rest); comma-separated.\n"
                  "Default: every class")
      ->delimiter(',')
      ->check(CLI::IsMember({"contact", "limit", "consistency", "task"}));
  add_number_option(*cmd, "--tolerance", flags->tolerance,
                    "Tolerance in the unit of each quantity (m, s, m/s, m/s^2, degrees)")
      ->check(non_negative_number())
      ->capture_default_str();
  add_number_option(*cmd, "--violations-per-type", flags->listed_per_type,
                    "Violations of each type listed in full (the first ones in time); all are\n"
                    "counted, the report's summary gives the count per type. 0 = list all")
      ->capture_default_str();
  flags->model.add_to(*cmd);
  cmd->footer(
      "Limits come from the plan's model (and each agent's own) unless a model flag gives\n"
      "them; the report lists the flags that overrode the plan under \"overridden\".\n" +
      import_formats_help());
  cmd->callback([flags, &exit_code] {
    exit_code = flags->inputs.size() == 1 ? validate_one(*flags) : validate_many(*flags);
  });
}

}  // namespace mapfkc::cli
