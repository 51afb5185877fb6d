// The digest that ties a validation report to the plan it judged
// (formats.md, "Validation report", `summary.plan_digest`), and the check
// that refuses a report of another plan before it is drawn or shown.
#pragma once

#include <string>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"

namespace mapfkc {

/// "fnv1a64v2:" and 16 lowercase hex digits: FNV-1a 64 over everything the
/// validator reads (formats.md, `summary.plan_digest`): the map's size and
/// which cells are passable, the plan's model, then the agents in file order
/// with id, goal, start and own model where present, and every state. The
/// metadata (`planner`) and how numbers are spelled are not part of it.
std::string plan_digest(const Plan& plan);

/// Whether `text` is a digest as plan_digest writes it.
bool is_plan_digest(const std::string& text);
/// Whether `text` is a digest of the first rule ("fnv1a64:", the agents'
/// states only), which reports read but check_report_of_plan refuses.
bool is_older_plan_digest(const std::string& text);

/// How far a report was tied to its plan.
enum class ReportMatch {
  digest,       // the digests are equal
  counts_only,  // the report has no digest: only its counts and agent ids matched
};

/// Throws InputError (one line naming both files and what differs) unless
/// `report` judged `plan`: the same agent and state counts, the same digest
/// when the report has one, and every agent id of a violation one of the
/// plan's. A digest of the older rule is refused by name; a report without a
/// digest (hand-made, or written before digests) is accepted on its counts,
/// and the caller says that it was not checked against the plan.
ReportMatch check_report_of_plan(const Report& report, const std::string& report_file,
                                 const Plan& plan, const std::string& plan_file);

}  // namespace mapfkc
