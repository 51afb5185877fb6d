#include "violation_timeline.hpp"

#include <algorithm>
#include <cstdio>
#include <unordered_map>

#include "mapfkc/format/number_text.hpp"

namespace mapfkc::render {
namespace {

/// The end of the faulty segment of a violation naming an agent and a state.
double segment_end(const Violation& v, const std::unordered_map<int, const PlanAgent*>& by_id) {
  if (v.agents.size() != 1 || !v.state) return v.t;
  const auto found = by_id.find(v.agents.front());
  if (found == by_id.end()) return v.t;
  const std::vector<State>& states = found->second->states;
  const auto next = static_cast<std::size_t>(*v.state) + 1;
  return *v.state >= 0 && next < states.size() ? states[next].t : v.t;
}

std::string number(double value) { return fixed_decimals(value, 2); }

std::string unit_of(ViolationType type) {
  const std::string_view unit = info(type).unit;
  return unit.empty() ? "" : " " + std::string(unit);
}

}  // namespace

ViolationTimeline::ViolationTimeline(const Report* report, const Plan& plan, double min_display_s) {
  if (report == nullptr) return;
  std::unordered_map<int, const PlanAgent*> by_id;
  for (const PlanAgent& agent : plan.agents) by_id.emplace(agent.id, &agent);
  for (const Violation& v : report->violations) {
    double end = v.t_end ? *v.t_end : segment_end(v, by_id);
    end = std::max(end, v.t + min_display_s);
    spans_.push_back({v.t, end, &v});
  }
  std::stable_sort(spans_.begin(), spans_.end(),
                   [](const Span& a, const Span& b) { return a.begin < b.begin; });
}

const std::vector<const Violation*>& ViolationTimeline::at(double t) {
  if (t < last_t_) {
    next_ = 0;
    open_.clear();
  }
  last_t_ = t;
  while (next_ < spans_.size() && spans_[next_].begin <= t) open_.push_back(next_++);
  std::erase_if(open_, [&](std::size_t i) { return spans_[i].end < t; });
  showing_.clear();
  for (std::size_t i : open_) showing_.push_back(spans_[i].violation);
  std::sort(showing_.begin(), showing_.end());  // the report's order: its storage order
  return showing_;
}

std::string describe_violation(const Violation& v) {
  std::string text = std::string(name_of(v.type)) + ": ";
  if (v.agents.size() == 2) {
    text += "agents " + std::to_string(v.agents[0]) + " and " + std::to_string(v.agents[1]);
  } else if (v.agents.size() == 1) {
    text += "agent " + std::to_string(v.agents[0]);
  }
  if (v.min_distance && v.required) {
    text += ", distance " + number(*v.min_distance) + " m < " + number(*v.required) + " m";
  } else if (v.value && v.limit) {
    text += ", " + number(*v.value) + unit_of(v.type) + " (limit " + number(*v.limit) +
            unit_of(v.type) + ")";
  } else if (!v.detail.empty()) {
    text += ", " + v.detail;
  }
  return text;
}

}  // namespace mapfkc::render
