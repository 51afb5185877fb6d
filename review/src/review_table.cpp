#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include "html_text.hpp"
#include "review_sections.hpp"

namespace mapfkc::review {
namespace {

using html::escape;
using html::exact;
using html::fixed;

/// What was measured against which limit: contact episodes compare the
/// distance between centres with the distance required; the others carry
/// value and limit in their type's unit.
struct Measured {
  std::optional<double> value;
  std::optional<double> limit;
  std::string_view unit;
};

Measured measured(const Violation& v) {
  if (v.min_distance && v.required) return {v.min_distance, v.required, "m"};
  return {v.value, v.limit, info(v.type).unit};
}

std::string cell(const std::string& text, const std::string& sort = {}, bool numeric = false) {
  std::string out = "<td";
  if (numeric) out += " class=\"num\"";
  if (!sort.empty()) out += " data-sort=\"" + sort + "\"";
  return out + ">" + text + "</td>";
}

std::string quantity(const std::optional<double>& x, std::string_view unit) {
  if (!x) return {};
  return fixed(*x, 3) + (unit.empty() ? "" : " " + escape(unit));
}

std::string agents_text(const Violation& v) {
  std::string out;
  for (std::size_t i = 0; i < v.agents.size(); ++i)
    out += (i ? ", " : "") + std::to_string(v.agents[i]);
  return out;
}

std::string detail_text(const Violation& v) {
  std::string out = escape(v.detail);
  const auto add = [&out](const std::string& part) { out += (out.empty() ? "" : "; ") + part; };
  if (v.at) add("at (" + fixed(v.at->x, 2) + ", " + fixed(v.at->y, 2) + ")");
  if (v.cell) add("cell (" + std::to_string(v.cell->x) + ", " + std::to_string(v.cell->y) + ")");
  if (v.state) add("state " + std::to_string(*v.state));
  return out;
}

/// The words of the detail before its first number ("speed jump" of "speed
/// jump 0.000 -> 2.000 (infinite acceleration)"): rows of one type and kind
/// are folded into one by the page's script.
std::string kind_of(const Violation& v) {
  const std::size_t end = v.detail.find_first_of("0123456789(-:;,");
  std::string kind = v.detail.substr(0, end);
  while (!kind.empty() && kind.back() == ' ') kind.pop_back();
  return html::cut(kind, 40);
}

std::string agents_list(const Violation& v) {
  std::string out;
  for (std::size_t i = 0; i < v.agents.size(); ++i)
    out += (i ? " " : "") + std::to_string(v.agents[i]);
  return out;
}

std::string violation_row(const Violation& v, std::size_t index) {
  const std::string_view klass = name_of(class_of(v.type));
  const std::string i = std::to_string(index);
  const Measured m = measured(v);
  std::string time = fixed(v.t, 3);
  if (v.t_end) time += "&ndash;" + fixed(*v.t_end, 3);
  std::string out =
      "<tr id=\"v" + i + "\" tabindex=\"0\" data-index=\"" + i + "\" data-class=\"" +
      std::string(klass) + "\" data-type=\"" + std::string(name_of(v.type)) + "\" data-t=\"" +
      exact(v.t) + "\"" + (v.t_end ? " data-t-end=\"" + exact(*v.t_end) + "\"" : std::string()) +
      " data-agents=\"" + agents_list(v) + "\" data-kind=\"" + escape(kind_of(v)) + "\">";
  out += cell(std::to_string(index + 1), i, true);
  out += cell(std::string(name_of(v.type)));
  out += cell("<span class=\"class-" + std::string(klass) + "\">" + std::string(klass) + "</span>",
              std::to_string(static_cast<int>(class_of(v.type))));
  out += cell(agents_text(v), v.agents.empty() ? "-1" : std::to_string(v.agents.front()));
  out += cell(time, exact(v.t), true);
  out += cell(quantity(m.value, m.unit), m.value ? exact(*m.value) : "NaN", true);
  out += cell(quantity(m.limit, m.unit), m.limit ? exact(*m.limit) : "NaN", true);
  out += "<td class=\"detail\">" + detail_text(v) + "</td></tr>\n";
  return out;
}

std::string filters(const Report& report) {
  const ClassCounts counts = report.counts_by_class();
  std::string out = "<div class=\"filters\" id=\"filters\">";
  for (std::size_t k = 0; k < kViolationClasses.size(); ++k) {
    const std::string name(name_of(kViolationClasses[k]));
    out += "<label><input type=\"checkbox\" class=\"class-filter\" data-class=\"" + name +
           "\" checked> <span class=\"class-" + name + "\">" + name + "</span> (" +
           std::to_string(counts[k]) + ")</label>";
  }
  out += "<label>type <select id=\"type-filter\"><option value=\"\">all types</option>";
  for (const auto& [type, count] : report.counts_by_type()) {
    if (count == 0) continue;
    const std::string name(name_of(type));
    out += "<option value=\"" + name + "\">" + name + " (" + std::to_string(count) + ")</option>";
  }
  out +=
      "</select></label>"
      "<label>agent <input type=\"text\" id=\"agent-filter\" size=\"8\" inputmode=\"numeric\" "
      "placeholder=\"any\" aria-label=\"agent id\"></label>"
      "<label><input type=\"checkbox\" id=\"fold\" checked> fold repeats</label>";
  return out + "<span class=\"shown\" id=\"shown\"></span></div>\n";
}

/// Which violations get a row: all of a type with at most `rows_per_type`;
/// of a type with more, `rows_per_type` spread evenly over its violations in
/// the report's (time) order, its first and its last among them.
std::vector<bool> listed_rows(const Report& report, std::size_t rows_per_type) {
  std::vector<bool> listed(report.violations.size(), true);
  if (rows_per_type == 0) return listed;
  std::map<ViolationType, std::vector<std::size_t>> of_type;
  for (std::size_t i = 0; i < report.violations.size(); ++i)
    of_type[report.violations[i].type].push_back(i);
  for (const auto& [type, indices] : of_type) {
    const std::size_t n = indices.size();
    if (n <= rows_per_type) continue;
    for (const std::size_t i : indices) listed[i] = false;
    for (std::size_t k = 0; k < rows_per_type; ++k) {
      const std::size_t pick = rows_per_type == 1 ? 0 : k * (n - 1) / (rows_per_type - 1);
      listed[indices[pick]] = true;
    }
  }
  return listed;
}

/// The violations the report file lists: all of `report`'s, or the first
/// `per_type` of each type.
std::size_t listed_in_file(const Report& report, std::size_t per_type) {
  if (per_type == 0) return report.violations.size();
  std::size_t listed = 0;
  std::map<ViolationType, std::size_t> seen;
  for (const Violation& v : report.violations)
    if (++seen[v.type] <= per_type) ++listed;
  return listed;
}

constexpr std::size_t kTimelineBins = 120;

/// Counts per class of the listed violations in kTimelineBins equal spans
/// of [0, end_s], drawn as stacked bars; a click on a span seeks the replay
/// (and the video) to its start.
std::string timeline(const Report& report, double end_s) {
  const double span = std::max(end_s, 1e-9) / kTimelineBins;
  std::vector<ClassCounts> bins(kTimelineBins, ClassCounts{});
  for (const Violation& v : report.violations) {
    const auto bin = static_cast<std::size_t>(std::clamp(v.t / span, 0.0, kTimelineBins - 1.0));
    ++bins[bin][static_cast<std::size_t>(class_of(v.type))];
  }
  std::size_t most = 1;
  for (const ClassCounts& c : bins) {
    std::size_t sum = 0;
    for (const std::size_t n : c) sum += n;
    most = std::max(most, sum);
  }
  constexpr double kHeight = 40.0;
  std::string out = "<svg class=\"timeline\" id=\"timeline\" viewBox=\"0 0 " +
                    std::to_string(kTimelineBins) + " " + fixed(kHeight, 0) +
                    "\" preserveAspectRatio=\"none\" role=\"img\" "
                    "aria-label=\"violations over time\">";
  for (std::size_t b = 0; b < kTimelineBins; ++b) {
    const double t0 = static_cast<double>(b) * span;
    std::string title = fixed(t0, 1) + "&ndash;" + fixed(t0 + span, 1) + " s:";
    double y = kHeight;
    std::string bars;
    for (std::size_t k = 0; k < kViolationClasses.size(); ++k) {
      const std::string name(name_of(kViolationClasses[k]));
      title += " " + std::to_string(bins[b][k]) + " " + name;
      if (bins[b][k] == 0) continue;
      const double h = kHeight * static_cast<double>(bins[b][k]) / static_cast<double>(most);
      y -= h;
      bars += "<rect x=\"" + std::to_string(b) + "\" y=\"" + fixed(y, 3) +
              "\" width=\"1\" height=\"" + fixed(h, 3) + "\" style=\"fill: var(--" + name +
              "-ring)\"/>";
    }
    // The whole span takes the click, bars or not.
    out += "<g data-t=\"" + exact(t0) + "\"><title>" + title + "</title><rect x=\"" +
           std::to_string(b) + "\" y=\"0\" width=\"1\" height=\"" + fixed(kHeight, 0) +
           "\" class=\"span\"/>" + bars + "</g>";
  }
  return out + "</svg>\n";
}

/// Said above a table that does not list everything: how many of each type
/// the page, the report and the validator have.
std::string cap_note(const Report& report, std::size_t shown, const std::string& report_file,
                     std::size_t file_listed) {
  const std::size_t total = report.violation_total();
  if (shown == total) return {};
  std::string out = "<p class=\"note cap\" id=\"cap-note\">This page lists " +
                    std::to_string(shown) + " of the " + std::to_string(total) +
                    " violations found, spread over the plan's time";
  if (file_listed < total) out += " (the report lists " + std::to_string(file_listed) + ")";
  out += "; by type:";
  const auto counts = report.counts_by_type();
  bool first = true;
  for (const auto& [type, count] : counts) {
    if (count == 0) continue;
    out +=
        std::string(first ? " " : ", ") + std::string(name_of(type)) + " " + std::to_string(count);
    first = false;
  }
  if (report_file.empty()) return out + ". The rest are in the validation report.</p>\n";
  return out + ". The rest are in <a href=\"" + escape(report_file) + "\">" + escape(report_file) +
         "</a>.</p>\n";
}

}  // namespace

std::string violation_section(const Report& report, const ReviewPageAssets& assets, double end_s) {
  std::string out = "<section id=\"violations-section\">\n<h2>Violations</h2>\n";
  if (report.violations.empty()) return out + "<p>The validator found none.</p>\n</section>\n";
  const std::vector<bool> listed = listed_rows(report, assets.rows_per_type);
  const auto shown = static_cast<std::size_t>(std::count(listed.begin(), listed.end(), true));
  out += filters(report);
  out += "<div class=\"timeline-box\"><p class=\"note\">Violations over time, per class";
  if (report.violations.size() < report.violation_total())
    out += " (of the " + std::to_string(report.violations.size()) + " the report lists)";
  out += "; a click seeks the replay.</p>\n" + timeline(report, end_s) + "</div>\n";
  out += cap_note(report, shown, assets.report_file,
                  listed_in_file(report, assets.report_file_per_type));
  out +=
      "<table class=\"violations\" id=\"violations\">\n<thead><tr>"
      "<th data-kind=\"num\"><button type=\"button\">#</button></th>"
      "<th><button type=\"button\">type</button></th>"
      "<th data-kind=\"num\"><button type=\"button\">class</button></th>"
      "<th data-kind=\"num\"><button type=\"button\">agents</button></th>"
      "<th data-kind=\"num\"><button type=\"button\">time, s</button></th>"
      "<th data-kind=\"num\"><button type=\"button\">value</button></th>"
      "<th data-kind=\"num\"><button type=\"button\">limit</button></th>"
      "<th>where and what</th></tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < report.violations.size(); ++i)
    if (listed[i]) out += violation_row(report.violations[i], i);
  return out + "</tbody>\n</table>\n</section>\n";
}

}  // namespace mapfkc::review
