// The digest that ties a validation report to the plan it judged
// (formats.md, "Validation report", `summary.plan_digest`), and the check
// that refuses a report of another plan before it is drawn or shown.
#pragma once

#include <string>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"

namespace mapfkc {

/// "fnv1a64:" and 16 lowercase hex digits: FNV-1a 64 over the plan's agents
/// in file order, each as its id (int64), goal x, y, its state count
/// (uint64) and every state's t, x, y, heading, v (IEEE-754 binary64, -0 as
/// +0), all little-endian. The map, models and metadata are not part of it:
/// the report carries the limits it used.
std::string plan_digest(const Plan& plan);

/// Whether `text` is a digest as plan_digest writes it.
bool is_plan_digest(const std::string& text);

/// Throws InputError (one line naming both files and what differs) unless
/// `report` judged `plan`: the same agent and state counts, the same digest
/// when the report has one (older reports have none and are accepted on the
/// counts), and every agent id of a violation one of the plan's.
void check_report_of_plan(const Report& report, const std::string& report_file, const Plan& plan,
                          const std::string& plan_file);

}  // namespace mapfkc
