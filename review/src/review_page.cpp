#include "mapfkc/review/review_page.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include "html_text.hpp"
#include "mapfkc/format/class_colours.hpp"
#include "mapfkc_review_page/page_assets.hpp"
#include "review_sections.hpp"

namespace mapfkc::review {
namespace {

using html::escape;
using html::fixed;
using html::row;

/// Sum of costs and makespan as the planner counts them: each agent's
/// arrival is when it reaches its goal for good (arrival_time).
struct PlanTotals {
  double sum_of_costs_s = 0;
  double makespan_s = 0;
  std::size_t own_models = 0;  // agents with a model of their own
};

PlanTotals totals_of(const Plan& plan) {
  PlanTotals totals;
  for (const PlanAgent& agent : plan.agents) {
    const double arrival = arrival_time(agent);
    totals.sum_of_costs_s += arrival;
    totals.makespan_s = std::max(totals.makespan_s, arrival);
    if (agent.model) ++totals.own_models;
  }
  return totals;
}

// Longest values shown whole in the summary; longer ones are cut, with the
// whole text on hover.
constexpr std::size_t kValueChars = 48;
constexpr std::size_t kKeyChars = 24;
constexpr std::size_t kPlannerKeys = 12;  // metadata keys listed; then "and N more"

std::string map_name(const Plan& plan) {
  const std::string size =
      std::to_string(plan.map.grid.width()) + "&times;" + std::to_string(plan.map.grid.height());
  if (plan.map.embedded()) return "embedded, " + size;
  return html::shortened(plan.map.file.filename().string(), kValueChars) + ", " + size;
}

/// A metadata value as one line of text: strings as they are, the rest as
/// compact JSON (bytes that are not UTF-8 replaced, never thrown on).
std::string json_text(const Json& value) {
  if (value.is_string()) return value.get<std::string>();
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

/// The plan's "planner" object as key/value rows: its algorithm first, each
/// other key below it; long keys and values cut with the whole on hover.
std::string planner_rows(const Plan& plan) {
  const Json& planner = plan.planner;
  if (!planner.is_object() || planner.empty()) {
    return row("planner", planner.is_object() || planner.is_null()
                              ? std::string("not given")
                              : html::shortened(json_text(planner), kValueChars));
  }
  std::string out;
  const auto algorithm = planner.find("algorithm");
  out += row("planner", algorithm != planner.end()
                            ? html::shortened(json_text(*algorithm), kValueChars)
                            : std::string("(no algorithm named)"));
  std::size_t listed = 0;
  for (auto it = planner.begin(); it != planner.end(); ++it) {
    if (it.key() == "algorithm") continue;
    if (listed == kPlannerKeys) {
      const std::size_t rest = planner.size() - listed - (algorithm != planner.end() ? 1 : 0);
      out +=
          row("&nbsp;&nbsp;&hellip;", "and " + std::to_string(rest) + " more keys", false, "meta");
      break;
    }
    ++listed;
    out += row("&nbsp;&nbsp;" + html::shortened(it.key(), kKeyChars),
               html::shortened(json_text(it.value()), kValueChars), false, "meta");
  }
  return out;
}

std::string verdict_html(const Report& report, const ClassCounts& counts) {
  const std::size_t total = report.violation_total();
  std::string out = "<p><span class=\"verdict " +
                    std::string(report.valid ? "feasible\">FEASIBLE" : "infeasible\">INFEASIBLE") +
                    "</span> ";
  if (total == 0) return out + "no violations</p>\n";
  out += std::to_string(total) + (total == 1 ? " violation" : " violations") + ":";
  for (std::size_t k = 0; k < kViolationClasses.size(); ++k) {
    out += std::string(k ? "," : "") + " " + std::to_string(counts[k]) + " " +
           std::string(name_of(kViolationClasses[k]));
  }
  return out + "</p>\n";
}

std::string summary_table(const Plan& plan, const Report& report, const ClassCounts& counts,
                          const ReviewPageAssets& assets) {
  const PlanTotals totals = totals_of(plan);
  std::string out = "<table class=\"summary\" id=\"summary\">\n";
  out += row("plan", html::shortened(assets.title, kValueChars));
  out += row("map", map_name(plan));
  out += planner_rows(plan);
  out += row("agents", std::to_string(report.agents), true);
  out += row("states", std::to_string(report.states), true);
  out += row("sum of costs", fixed(totals.sum_of_costs_s, 3) + " s", true);
  out += row("makespan", fixed(totals.makespan_s, 3) + " s", true);
  out += row("violations", std::to_string(report.violation_total()), true);
  if (report.violation_total() > report.violations.size())
    out += row("&nbsp;&nbsp;listed in the report", std::to_string(report.violations.size()), true);
  for (std::size_t k = 0; k < kViolationClasses.size(); ++k) {
    out += row("&nbsp;&nbsp;" + std::string(name_of(kViolationClasses[k])),
               std::to_string(counts[k]), true);
  }
  if (totals.own_models > 0)
    out += row("agents with their own model", std::to_string(totals.own_models), true);
  return out + "</table>\n";
}

std::string limit_text(const std::optional<double>& value, std::string_view unit) {
  return value ? fixed(*value, 3) + " " + std::string(unit) : std::string("unlimited");
}

/// The plan's model beside the limits the report was judged with; limits
/// given on the command line are marked.
std::string model_table(const Plan& plan, const Report& report) {
  const Model& m = plan.model;
  const ReportLimits& l = report.limits;
  struct Line {
    std::string_view name, label;
    std::string plan, judged;
  };
  const Line lines[] = {
      {"radius", "radius", fixed(m.radius_m, 3) + " m", fixed(l.radius_m, 3) + " m"},
      {"v_max", "v_max", fixed(m.v_max, 3) + " m/s", fixed(l.v_max, 3) + " m/s"},
      {"a_max", "a_max", limit_text(m.a_max, "m/s&sup2;"), limit_text(l.a_max, "m/s&sup2;")},
      {"d_max", "d_max", limit_text(m.d_max, "m/s&sup2;"), limit_text(l.d_max, "m/s&sup2;")},
      {"turn_time", "turn time (90&deg;)", fixed(m.turn_time_s, 3) + " s",
       fixed(l.turn_time_s, 3) + " s"},
  };
  std::string out =
      "<table class=\"model\" id=\"model\">\n<tr><th></th><th>plan's model</th><th>judged "
      "with</th></tr>\n";
  for (const Line& line : lines) {
    const bool overridden = std::find(report.overridden.begin(), report.overridden.end(),
                                      line.name) != report.overridden.end();
    out += "<tr><th>" + std::string(line.label) + "</th><td>" + line.plan + "</td><td" +
           (overridden ? " class=\"overridden\">" + line.judged + " (overridden)"
                       : ">" + line.judged) +
           "</td></tr>\n";
  }
  out += "<tr><th>tolerance</th><td></td><td>" + html::exact(l.tolerance) + "</td></tr>\n";
  return out + "</table>\n";
}

std::string video_section(const ReviewPageAssets& assets) {
  if (assets.video.empty()) return {};
  return "<section id=\"video-section\">\n<h2>Video</h2>\n<video id=\"replay\" src=\"" +
         escape(assets.video) + "\" controls muted preload=\"auto\" data-from-s=\"" +
         html::exact(assets.video_from_s) + "\" data-speed=\"" + html::exact(assets.video_speed) +
         "\" data-lead-s=\"" + html::exact(assets.lead_s) + "\">The replay video: <a href=\"" +
         escape(assets.video) + "\">" + escape(assets.video) +
         "</a></video>\n<p class=\"note\">A click on a violation below shows it from " +
         html::fixed(assets.lead_s, 1) + " s before.</p>\n</section>\n";
}

std::string figure(const std::string& file, std::string_view id, const std::string& caption) {
  if (file.empty()) return {};
  return "<figure id=\"" + std::string(id) + "\"><img class=\"figure\" src=\"" + escape(file) +
         "\" alt=\"" + caption + "\"><figcaption>" + caption + "</figcaption></figure>\n";
}

std::string figures_section(const ReviewPageAssets& assets) {
  const std::string inner =
      figure(assets.chart, "chart", "Velocity profiles: speed against time, limits marked") +
      figure(assets.heatmap, "heatmap",
             "Occupancy: seconds each cell is covered by some agent (scale top " +
                 fixed(assets.heatmap_info.max_seconds, 1) + " s)");
  if (!assets.pictures_missing.empty()) {
    return "<section id=\"pictures-missing\">\n<h2>Figures</h2>\n<p class=\"note\">No video, "
           "chart, violation sheet or heatmap: " +
           escape(assets.pictures_missing) + ".</p>\n</section>\n";
  }
  if (inner.empty()) return {};
  return "<section>\n<h2>Figures</h2>\n<div class=\"figures\">\n" + inner + "</div>\n</section>\n";
}

/// The latest time of any agent's states: where the plan ends.
double plan_end_s(const Plan& plan) {
  double end = 0.0;
  for (const PlanAgent& agent : plan.agents)
    if (!agent.states.empty()) end = std::max(end, agent.states.back().t);
  return end;
}

/// The class colours as CSS variables: --contact (text) and --contact-ring, …
std::string class_colour_css() {
  std::string out = ":root {";
  for (const ClassColours& c : kClassColours) {
    const std::string name(name_of(c.klass));
    out += " --" + name + ": " + hex_colour(c.ink) + "; --" + name +
           "-ring: " + hex_colour(c.ring) + ";";
  }
  out += " }\n";
  for (const ClassColours& c : kClassColours) {
    const std::string name(name_of(c.klass));
    out += ".class-" + name + " { color: var(--" + name + "); font-weight: 600; }\n";
  }
  return out;
}

}  // namespace

std::string format_review_page(const Plan& plan, const Report& report,
                               const ReviewPageAssets& assets) {
  const ClassCounts counts = report.counts_by_class();
  const std::string title = escape(html::cut(assets.title, 120));
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>mapfkc review: " +
      title + "</title>\n<style>\n" + class_colour_css() + std::string(page::kReviewCss) +
      "</style>\n</head>\n<body>\n<h1>Review of " + title + "</h1>\n" +
      verdict_html(report, counts) +
      "<div class=\"top\">\n<section class=\"summary-section\">\n<h2>Summary</h2>\n" +
      summary_table(plan, report, counts, assets) + "<h2>Model</h2>\n" + model_table(plan, report) +
      "</section>\n" + replay_section(plan, assets) + "</div>\n" +
      execution_section(plan, plan_end_s(plan)) + tasks_section(plan) +
      violation_section(report, assets, plan_end_s(plan)) + video_section(assets) +
      sheet_section(report, assets) + figures_section(assets);
  out += "<footer>Written by <code>mapfkc report</code>";
  if (!assets.report_file.empty()) {
    out += " from the validation report <a href=\"" + escape(assets.report_file) + "\">" +
           escape(assets.report_file) + "</a>";
  }
  out += ".</footer>\n";
  for (const std::string_view script : {page::kNumberTextJs, page::kReplayMotionJs,
                                        page::kReplayTasksJs, page::kReplayJs, page::kReviewJs})
    out += "<script>\n" + std::string(script) + "</script>\n";
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace mapfkc::review
