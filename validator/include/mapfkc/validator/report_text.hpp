// The human summary of a report, as `mapfkc validate` prints it: one line per
// violation (e.g. "t=12.345 collision agents 3,7: distance 0.812 < 1.000 at
// (10.50, 4.00), …"), the counts per type and class, the agents with most
// violations, and a verdict line.
#pragma once

#include <string>
#include <vector>

#include "mapfkc/format/report.hpp"

namespace mapfkc::validator {

/// One line, without a line ending.
std::string violation_line(const Violation& violation);

/// "feasible: 20 agents, 412 states, 0 violations" or "infeasible: …".
std::string verdict_line(const Report& report);

/// For each type with more violations found than listed, one line saying how
/// many more ("... and 498500 more collision violations, counted but not listed").
std::vector<std::string> omitted_lines(const Report& report);

/// The summary of an infeasible report, nothing for a feasible one:
///   "by type: collision 3, speed 196"
///   "by class: contact 3, limit 196, consistency 0"
///   "most violations: agent 14 (52), agent 3 (40), …" (at most `top_agents`,
///   counted over the listed violations, a pair counting for both; the line
///   says "among the N listed" when the list is cut).
std::vector<std::string> summary_lines(const Report& report, std::size_t top_agents = 5);

struct ReportTextOptions {
  bool summary_only = false;  // leave out the violation lines (`validate --summary`)
};

/// The whole text `validate` prints: the violation lines and the counted but
/// unlisted ones (unless summary_only), then summary_lines() and the verdict
/// line last, each line ending in "\n".
std::string report_text(const Report& report, const ReportTextOptions& options = {});

}  // namespace mapfkc::validator
