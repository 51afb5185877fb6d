#include "mapfkc/format/plan.hpp"

#include <unordered_set>

#include "mapfkc/format/common_fields.hpp"
#include "mapfkc/format/file_io.hpp"
#include "mapfkc/format/limits.hpp"

namespace mapfkc {
namespace fs = std::filesystem;

std::size_t Plan::state_count() const {
  std::size_t n = 0;
  for (const PlanAgent& a : agents) n += a.states.size();
  return n;
}

namespace {

std::vector<State> read_states(const JsonCursor& field, std::size_t& total) {
  const std::size_t count = field.array_size(1);
  total += count;
  if (total > limits::kMaxPlanStates) {
    field.fail("plan has more states than the limit of " + std::to_string(limits::kMaxPlanStates));
  }
  std::vector<State> states;
  states.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const JsonCursor s = field[k];
    if (s.array_size() != 5) {
      s.fail("a state must be five numbers [t, x, y, heading, v], found " +
             std::to_string(s.value().is_array() ? s.value().size() : 0));
    }
    // Only the types are checked here: negative speeds, headings outside
    // [0, 360) and backwards time are the validator's to report.
    states.push_back(
        State{s[0].number(), s[1].number(), s[2].number(), s[3].number(), s[4].number()});
  }
  return states;
}

}  // namespace

Plan parse_plan(std::string_view text, const fs::path& path) {
  const std::string file = path.string();
  const Json doc = parse_json_text(text, file);
  const JsonCursor root(doc, file);
  expect_format(root, kPlanFormat, 1);
  Plan plan;
  plan.model = read_model(root["model"]);
  if (auto p = root.find("planner")) {
    p->expect_object();
    plan.planner = p->value();
  }
  const JsonCursor agents = root["agents"];
  const std::size_t count = agents.array_size();
  if (count > limits::kMaxAgents)
    agents.fail("more agents than the limit of " + std::to_string(limits::kMaxAgents));
  plan.map = read_map_field(root["map"], path);
  std::unordered_set<int> ids;
  std::size_t total_states = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const JsonCursor a = agents[i];
    a.expect_object();
    PlanAgent agent;
    const JsonCursor id = a["id"];
    agent.id = id.integer();
    if (agent.id < 0) id.fail("agent id must be non-negative, found " + std::to_string(agent.id));
    if (!ids.insert(agent.id).second) id.fail("duplicate agent id " + std::to_string(agent.id));
    agent.goal = read_point(a["goal"]);
    if (auto s = a.find("start")) agent.start = read_point(*s);
    if (auto m = a.find("model")) agent.model = read_model(*m);
    agent.states = read_states(a["states"], total_states);
    plan.agents.push_back(std::move(agent));
  }
  return plan;
}

Plan read_plan(const fs::path& path) { return parse_plan(read_text_file(path), path); }

namespace {

Json point_json(Point p) {
  // Whole numbers are written as integers, as cells are in the spec's example.
  auto coordinate = [](double v) {
    return v == static_cast<double>(static_cast<long long>(v)) && std::abs(v) < 1e15
               ? Json(static_cast<long long>(v))
               : Json(v);
  };
  return Json::array({coordinate(p.x), coordinate(p.y)});
}

}  // namespace

std::string format_plan(const Plan& plan, const fs::path& out_path) {
  Json agents = Json::array();
  for (const PlanAgent& a : plan.agents) {
    Json agent{{"id", a.id}};
    if (a.start) agent["start"] = point_json(*a.start);
    agent["goal"] = point_json(a.goal);
    if (a.model) agent["model"] = model_json(*a.model);
    Json states = Json::array();
    for (const State& s : a.states)
      states.push_back(Json::array({s.t, s.x, s.y, s.heading_deg, s.v}));
    agent["states"] = std::move(states);
    agents.push_back(std::move(agent));
  }
  const Json doc{{"format", kPlanFormat},
                 {"version", 1},
                 {"map", map_field_json(plan.map, out_path)},
                 {"model", model_json(plan.model)},
                 {"planner", plan.planner},
                 {"agents", std::move(agents)}};
  return format_json_document(doc);
}

void write_plan(const Plan& plan, const fs::path& out_path) {
  write_text_file_atomic(out_path, format_plan(plan, out_path));
}

}  // namespace mapfkc
