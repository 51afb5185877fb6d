// import/classical_path.hpp: one conversion of per-tick grid poses into
// states, used by every grid importer.
#include <doctest/doctest.h>

#include "mapfkc/import/classical_path.hpp"

using namespace mapfkc;
using namespace mapfkc::import;

TEST_CASE("import classical path: oriented cells turn over a timestep, moves follow the heading") {
  const std::vector<OrientedCell> path{{{0, 0}, 270}, {{0, 0}, 0},  {{1, 0}, 0},
                                       {{1, 0}, 90},  {{1, 1}, 90}, {{1, 1}, 90}};
  const std::vector<State> expected{
      {0, 0, 0, 270, 0}, {1, 0, 0, 0, 0},  {1, 0, 0, 0, 1},  {2, 1, 0, 0, 1},  {2, 1, 0, 0, 0},
      {3, 1, 0, 90, 0},  {3, 1, 0, 90, 1}, {4, 1, 1, 90, 1}, {4, 1, 1, 90, 0}, {5, 1, 1, 90, 0}};
  CHECK(oriented_path_states(path, 1.0) == expected);
  // A move sideways to the declared heading gets instant turns before and after it.
  const std::vector<State> sideways = oriented_path_states({{{0, 0}, 90}, {{1, 0}, 90}}, 2.0);
  CHECK(sideways == std::vector<State>{{0, 0, 0, 90, 0},
                                       {0, 0, 0, 0, 0},
                                       {0, 0, 0, 0, 0.5},
                                       {2, 1, 0, 0, 0.5},
                                       {2, 1, 0, 0, 0},
                                       {2, 1, 0, 90, 0}});
}

TEST_CASE("import classical path: sub-cell ticks write states at cell centres and changes only") {
  std::vector<TickPose> poses;
  for (int k = 0; k <= 8; ++k) poses.push_back({k * 0.25, 0.0, 0.0});
  poses.push_back(poses.back());  // a pause
  for (int k = 1; k <= 2; ++k) poses.push_back({2.0 + k * 0.25, 0.0, 0.0});
  const std::vector<State> states = pose_path_states(poses, 0.25);
  const std::vector<State> expected{{0, 0, 0, 0, 0},    {0, 0, 0, 0, 1},      {1, 1, 0, 0, 1},
                                    {2, 2, 0, 0, 1},    {2, 2, 0, 0, 0},      {2.25, 2, 0, 0, 0},
                                    {2.25, 2, 0, 0, 1}, {2.75, 2.5, 0, 0, 1}, {2.75, 2.5, 0, 0, 0}};
  CHECK(states == expected);
  // A quarter turn spread over four ticks is one turn; headless poses face their first move.
  std::vector<TickPose> turning;
  for (int k = 0; k <= 4; ++k) turning.push_back({0.0, 0.0, 22.5 * k});
  CHECK(pose_path_states(turning, 0.5) == std::vector<State>{{0, 0, 0, 0, 0}, {2, 0, 0, 90, 0}});
  CHECK(classical_path_states({{0, 0}, {0, 0}, {0, 1}}, 1.0).front().heading_deg == 90.0);
}
