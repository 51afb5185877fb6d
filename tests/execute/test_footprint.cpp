#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "mapfkc/execute/footprint.hpp"
#include "mapfkc/planner/sweep.hpp"

using namespace mapfkc;
using namespace mapfkc::execute;

namespace {

const Grid kGrid(std::vector<std::string>(9, std::string(9, '.')));

// Does a disk of radius r at p overlap the interior of the tile? Computed
// from the tile's own square, sampled along the move.
bool overlaps(const Tiling& tiling, int tile, Point p, double r) {
  const double size = 1.0 / tiling.per_cell();
  const int columns = kGrid.width() * tiling.per_cell();
  const double x0 = (tile % columns) * size - 0.5;
  const double y0 = (tile / columns) * size - 0.5;
  const double dx = std::max({0.0, x0 - p.x, p.x - (x0 + size)});
  const double dy = std::max({0.0, y0 - p.y, p.y - (y0 + size)});
  return dx * dx + dy * dy < r * r;
}

}  // namespace

TEST_CASE("footprint: at r <= 0.5 a move covers its two cells, as the planner's sweep says") {
  for (double r : {0.2, 0.35, 0.5}) {
    const Tiling tiling(kGrid, r);
    CHECK(tiling.per_cell() == 1);
    std::vector<int> tiles;
    tiling.covered({4, 4}, {5, 4}, tiles);
    CHECK(tiles == std::vector<int>{kGrid.index({4, 4}), kGrid.index({5, 4})});
    tiles.clear();
    tiling.covered({4, 4}, {4, 4}, tiles);
    CHECK(tiles == std::vector<int>{kGrid.index({4, 4})});
    // The planner's sweep of the same move (reach 2r): the same two cells.
    const planner::Phase phase{0.0, 1.0, 0.0, 1.0, 1.0, 1.0};
    const std::vector<planner::SweptCell> swept = planner::sweep_move({&phase, 1}, 2.0 * r);
    REQUIRE(swept.size() == 2);
    CHECK(swept[0].cell == planner::CellOffset{0, 0});
    CHECK(swept[1].cell == planner::CellOffset{1, 0});
  }
}

TEST_CASE("footprint: the tiles and spans hold every tile the disk overlaps, sampled") {
  for (double r : {0.3, 0.5, 0.55, 0.7, 0.9}) {
    const Tiling tiling(kGrid, r);
    const Point moves[][2] = {
        {{4, 4}, {5, 4}}, {{4, 4}, {4, 3}}, {{4, 4}, {3, 4}}, {{4, 4}, {4, 5}}};
    for (const auto& m : moves) {
      std::vector<int> tiles;
      tiling.covered(m[0], m[1], tiles);
      for (int tile = 0; tile < tiling.count(); ++tile) {
        const bool listed = std::binary_search(tiles.begin(), tiles.end(), tile);
        const auto [u_in, u_out] = tiling.cover_span(m[0], m[1], tile);
        bool seen = false;
        for (int i = 0; i <= 1000; ++i) {
          const double u = i / 1000.0;
          const Point p{m[0].x + u * (m[1].x - m[0].x), m[0].y + u * (m[1].y - m[0].y)};
          if (!overlaps(tiling, tile, p, r)) continue;
          seen = true;
          CHECK(u >= u_in - 1e-12);
          CHECK(u <= u_out + 1e-12);
        }
        CAPTURE(r);
        CAPTURE(tile);
        if (seen) CHECK(listed);
      }
    }
  }
}

TEST_CASE("footprint: above r = 0.5 two disks resting two cells apart cover disjoint tiles") {
  for (double r : {0.6, 0.9, 0.99}) {
    const Tiling tiling(kGrid, r);
    CHECK(tiling.per_cell() == 2);
    std::vector<int> a, b, common;
    tiling.covered({2, 4}, {2, 4}, a);
    tiling.covered({4, 4}, {4, 4}, b);
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
    CHECK(common.empty());
  }
}
