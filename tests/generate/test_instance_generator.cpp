#include <set>

#include "mapfkc/format/instance.hpp"
#include "mapfkc/format/movingai.hpp"
#include "mapfkc/generate/instance_generator.hpp"
#include "mapfkc/generate/warehouse_map.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using namespace mapfkc::generate;

namespace {

MapRef preset(const char* name) {
  MapRef ref;
  ref.grid = warehouse_map(*warehouse_preset(name));
  return ref;
}

bool is_task_cell(const Grid& g, Cell c) {
  if (c.x == 0) return true;
  for (Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
    const Cell n{c.x + d.x, c.y + d.y};
    if (g.in_bounds(n) && !g.passable(n)) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("generated instances have the paper's properties over many seeds") {
  const MapRef map = preset("map1");
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    CAPTURE(seed);
    InstanceSpec spec;
    spec.agents = 30;
    spec.seed = seed;
    const Instance i = generate_instance(map, spec);
    REQUIRE(i.agents.size() == 30);
    std::set<int> endpoints;
    std::set<int> headings;
    for (const InstanceAgent& a : i.agents) {
      CHECK(map.grid.passable(a.start));
      CHECK(map.grid.passable(a.goal));
      CHECK((is_task_cell(map.grid, a.start) || is_task_cell(map.grid, a.goal)));
      // Distinct starts, distinct goals, no start equal to another's goal.
      CHECK(endpoints.insert(map.grid.index(a.start)).second);
      CHECK(endpoints.insert(map.grid.index(a.goal)).second);
      headings.insert(a.heading_deg);
    }
    CHECK(headings.size() > 1);
    CHECK(ill_formed_agents(map.grid, i.agents).empty());
    CHECK_NOTHROW(check_instance_agents(i, "generated"));
  }
}

TEST_CASE("the same seed gives the same bytes, another seed another instance") {
  const MapRef map = preset("map2");
  InstanceSpec spec;
  spec.agents = 60;
  spec.seed = 3;
  const std::string a = format_instance(generate_instance(map, spec), "i.json");
  CHECK(a == format_instance(generate_instance(map, spec), "i.json"));
  spec.seed = 4;
  CHECK(a != format_instance(generate_instance(map, spec), "i.json"));
}

TEST_CASE("ill-formed agents are found: an endpoint that walls off a corridor") {
  // A one-cell-wide corridor: agent 1's start sits in it, cutting agent 0 off.
  const Grid g({"....."});
  std::vector<InstanceAgent> agents(2);
  agents[0].start = {0, 0};
  agents[0].goal = {4, 0};
  agents[1].start = {2, 0};
  agents[1].goal = {3, 0};
  CHECK(ill_formed_agents(g, agents) == std::vector<std::size_t>{0});
  agents[1].start = {1, 0};
  agents[1].goal = {2, 0};
  agents[0].goal = {3, 0};
  CHECK(ill_formed_agents(g, agents) == std::vector<std::size_t>{0});
}

TEST_CASE("a map too small for the agents is refused, not filled with an ill-formed instance") {
  MapRef map;
  map.grid = Grid({"....", "@@@@", "...."});
  InstanceSpec spec;
  spec.agents = 5;
  mapfkc::test::expect_input_error([&] { generate_instance(map, spec); }, "too few for 5 agents");
  // Without shelves only the two station cells can hold a task endpoint.
  map.grid = Grid({"......", "......"});
  spec.agents = 3;
  mapfkc::test::expect_input_error([&] { generate_instance(map, spec); },
                                   "keeping the instance well-formed");
}
