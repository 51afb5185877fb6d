#include <doctest/doctest.h>

#include "mapfkc/import/section_path.hpp"

using namespace mapfkc;
using namespace mapfkc::import;

TEST_CASE("section path: headings y-up become mapfkc's, moves face their travel") {
  CHECK(heading_from_y_up(90) == 270);
  CHECK(heading_from_y_up(0) == 0);
  CHECK(heading_from_y_up(270) == 90);
  CHECK(heading_from_y_up(-45) == 45);
  CHECK(travel_heading({0, 0}, {0, 1}) == 90);  // down the rows
  CHECK(travel_heading({1, 0}, {0, 0}) == 180);
}

TEST_CASE("section path: a stop between moves of different speeds, a turn in the wait") {
  const std::vector<Section> sections{
      {{0, 0}, {1, 0}, 1.0}, {{1, 0}, {3, 0}, 1.0}, {{3, 0}, {3, 0}, 0.5}, {{3, 0}, {3, 1}, 1.0}};
  const std::vector<State> states = section_states(sections, std::nullopt, std::nullopt);
  CHECK(states == std::vector<State>{{0, 0, 0, 0, 0},
                                     {0, 0, 0, 0, 1},
                                     {1, 1, 0, 0, 1},
                                     {1, 1, 0, 0, 0},
                                     {1, 1, 0, 0, 2},
                                     {2, 3, 0, 0, 2},
                                     {2, 3, 0, 0, 0},
                                     {2.5, 3, 0, 90, 0},
                                     {2.5, 3, 0, 90, 1},
                                     {3.5, 3, 1, 90, 1},
                                     {3.5, 3, 1, 90, 0}});
}

TEST_CASE("section path: an instant turn where no wait precedes a new direction") {
  const std::vector<State> states =
      section_states({{{0, 0}, {1, 0}, 1.0}, {{1, 0}, {1, 1}, 1.0}}, 180.0, 0.0);
  CHECK(states.front() == State{0, 0, 0, 180, 0});
  CHECK(states[1] == State{0, 0, 0, 0, 0});  // instant turn before the first move
  CHECK(states[4] == State{1, 1, 0, 0, 0});
  CHECK(states[5] == State{1, 1, 0, 90, 0});
  CHECK(states.back() == State{2, 1, 1, 90, 0});  // no final turn without a section for it
}
