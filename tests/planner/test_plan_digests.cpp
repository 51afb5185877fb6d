// Plans are byte-stable across changes of the search's data layout: each line of plan_digests.txt
// names a small run and the FNV-1a digest of its plan's bytes; the run is planned again, validated,
// and its digest compared. A line whose digest differs is printed with the new one.
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/generate/instance_generator.hpp"
#include "mapfkc/planner/planner.hpp"
#include "plan_checks.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using namespace mapfkc::planner;

namespace {

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

Heuristic heuristic_of(const std::string& name) {
  if (name == "h1") return Heuristic::h1;
  if (name == "h3") return Heuristic::h3;
  REQUIRE(name == "h2");
  return Heuristic::h2;
}

// "key=value" into the options; false for an unknown key.
bool apply(const std::string& token, PlannerOptions& o) {
  const auto eq = token.find('=');
  if (eq == std::string::npos) return false;
  const std::string key = token.substr(0, eq);
  const std::string value = token.substr(eq + 1);
  if (key == "h") {
    o.heuristic = heuristic_of(value);
  } else if (key == "step") {
    o.speed_step = std::stod(value);
  } else if (key == "fixed") {
    o.fixed_speed = std::stod(value);
  } else if (key == "w") {
    o.suboptimality = std::stod(value);
  } else if (key == "res") {
    o.arrival_resolution_s = std::stod(value);
  } else if (key == "ends") {
    o.heuristic_sees_endpoints = value == "1";
  } else {
    return false;
  }
  return true;
}

}  // namespace

TEST_CASE("plan digests: small runs of every heuristic and option give the recorded bytes") {
  std::ifstream list(test::data("planner/plan_digests.txt"));
  REQUIRE(list);
  std::string line;
  int runs = 0;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    CAPTURE(line);
    std::istringstream in(line);
    std::string map;
    int agents = 0;
    std::uint64_t seed = 0;
    in >> map >> agents >> seed;
    std::vector<std::string> tokens;
    for (std::string t; in >> t;) tokens.push_back(t);
    REQUIRE(!tokens.empty());
    const std::string recorded = tokens.back();
    tokens.pop_back();
    PlannerOptions options;
    for (const std::string& t : tokens) REQUIRE(apply(t, options));

    generate::InstanceSpec spec;
    spec.agents = agents;
    spec.seed = seed;
    const Instance instance =
        generate::generate_instance(map_ref_from_file(test::samples("maps/" + map)), spec);
    const PlanResult result = plan_instance(instance, options);
    test::check_plan(instance, result);
    Plan plan = result.plan;
    plan.map.file.clear();  // embedded: the bytes do not depend on the checkout's path
    std::ostringstream digest;
    digest << std::hex << fnv1a(format_plan(plan, "plan.json"));
    if (digest.str() != recorded)
      MESSAGE("now: " << line.substr(0, line.rfind(' ')) << " " << digest.str());
    CHECK(digest.str() == recorded);
    ++runs;
  }
  CHECK(runs >= 10);
}
