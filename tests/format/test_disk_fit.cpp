// Where a disk fits the static map (format/disk_fit.hpp): the distance to a
// cell's square, rest and moves on an open map and beside a blocked cell.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mapfkc/format/disk_fit.hpp"

using mapfkc::Cell;
using mapfkc::DiskFit;
using mapfkc::Grid;

namespace {

constexpr int kEast = 0;
constexpr int kWest = 2;

}  // namespace

TEST_CASE("segment_to_square: from a centre or a one-cell move to a cell's square") {
  CHECK(mapfkc::segment_to_square({0, 0}, {0, 0}, 1, 0) == 0.5);
  CHECK(mapfkc::segment_to_square({0, 0}, {0, 0}, 1, 1) == std::hypot(0.5, 0.5));
  CHECK(mapfkc::segment_to_square({0, 0}, {1, 0}, 1, 1) == 0.5);
  CHECK(mapfkc::segment_to_square({0, 0}, {1, 0}, 3, 2) == std::hypot(1.5, 1.5));
  CHECK(mapfkc::segment_to_square({0, 0}, {1, 0}, 1, 0) == 0.0);
}

TEST_CASE("DiskFit: the map's edge and blocked cells keep wide disks off") {
  const Grid open(std::vector<std::string>(5, "....."));
  // Half a cell touches the edge and the blocked cell, which is allowed.
  const DiskFit half(open, 0.5);
  CHECK(half.any());
  CHECK(half.rests(open.index({0, 0})));
  CHECK(half.moves(open.index({0, 0}), kEast));
  CHECK_FALSE(half.moves(open.index({0, 0}), kWest));
  // 0.7 fits the inner 3 x 3 cells only, and moves between them.
  const DiskFit wide(open, 0.7);
  for (int i = 0; i < open.cell_count(); ++i) {
    const Cell c = open.cell(i);
    CAPTURE(c.x);
    CAPTURE(c.y);
    CHECK(wide.rests(i) == (c.x >= 1 && c.x <= 3 && c.y >= 1 && c.y <= 3));
  }
  CHECK(wide.moves(open.index({1, 1}), kEast));
  CHECK_FALSE(wide.moves(open.index({1, 1}), kWest));
  // 1.6 rests on the centre alone and moves nowhere; 2.6 fits nowhere.
  const DiskFit wider(open, 1.6);
  CHECK(wider.rests(open.index({2, 2})));
  CHECK_FALSE(wider.rests(open.index({1, 2})));
  for (int d = 0; d < 4; ++d) CHECK_FALSE(wider.moves(open.index({2, 2}), d));
  CHECK(wider.any());
  CHECK_FALSE(DiskFit(open, 2.6).any());

  const Grid pillar({".....", ".....", "..@..", ".....", "....."});
  const DiskFit beside(pillar, 0.5);
  CHECK_FALSE(beside.rests(pillar.index({2, 2})));
  CHECK(beside.rests(pillar.index({1, 2})));
  CHECK_FALSE(beside.moves(pillar.index({1, 2}), kEast));
  CHECK(beside.moves(pillar.index({1, 1}), kEast));
  // Past half a cell, the pillar's four neighbours are closed, its
  // diagonal ones open.
  const DiskFit past(pillar, 0.51);
  CHECK_FALSE(past.rests(pillar.index({1, 2})));
  CHECK(past.rests(pillar.index({1, 1})));
  CHECK_FALSE(past.moves(pillar.index({1, 1}), kEast));
}
