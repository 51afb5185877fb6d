#include <algorithm>

#include "mapfkc/format/movingai.hpp"
#include "mapfkc/generate/warehouse_map.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using namespace mapfkc::generate;

namespace {

// Counts the maximal rectangles of blocked cells and checks they all have
// the same size, returning it and the count.
struct Blocks {
  int count = 0;
  int width = 0;
  int height = 0;
  bool uniform = true;
};

Blocks find_blocks(const Grid& g) {
  Blocks b;
  std::vector<char> seen(static_cast<std::size_t>(g.cell_count()), 0);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (g.passable(x, y) || seen[static_cast<std::size_t>(g.index({x, y}))]) continue;
      int w = 0;
      while (x + w < g.width() && !g.passable(x + w, y)) ++w;
      int h = 0;
      while (y + h < g.height() && !g.passable(x, y + h)) ++h;
      for (int yy = y; yy < y + h; ++yy) {
        for (int xx = x; xx < x + w; ++xx) {
          b.uniform = b.uniform && !g.passable(xx, yy);
          seen[static_cast<std::size_t>(g.index({xx, yy}))] = 1;
        }
      }
      if (b.count == 0) {
        b.width = w;
        b.height = h;
      }
      b.uniform = b.uniform && w == b.width && h == b.height;
      ++b.count;
    }
  }
  return b;
}

}  // namespace

TEST_CASE("the paper's presets have the paper's sizes, blocks and a free station column") {
  struct Expect {
    const char* name;
    int width, height, blocks, block_w, block_h;
  };
  for (const Expect e : {Expect{"map1", 46, 24, 25, 5, 2}, Expect{"map2", 142, 46, 100, 10, 2},
                         Expect{"map3", 352, 66, 225, 20, 2}}) {
    CAPTURE(e.name);
    const Grid g = warehouse_map(*warehouse_preset(e.name));
    CHECK(g.width() == e.width);
    CHECK(g.height() == e.height);
    const Blocks b = find_blocks(g);
    CHECK(b.uniform);
    CHECK(b.count == e.blocks);
    CHECK(b.width == e.block_w);
    CHECK(b.height == e.block_h);
    for (int y = 0; y < g.height(); ++y) CHECK(g.passable(0, y));
    // Spread symmetrically: top-bottom mirror exactly; left-right (beside
    // the station column) the gaps differ by at most one cell.
    for (int y = 0; y < g.height(); ++y) {
      for (int x = 1; x < g.width(); ++x)
        REQUIRE(g.passable(x, y) == g.passable(x, g.height() - 1 - y));
    }
    int row = 0;  // the first row through a line of blocks
    while (std::all_of(g.rows()[static_cast<std::size_t>(row)].begin(),
                       g.rows()[static_cast<std::size_t>(row)].end(),
                       [](char c) { return c == '.'; })) {
      ++row;
    }
    std::vector<int> gaps{0};
    for (int x = 1; x < g.width(); ++x) {
      if (g.passable(x, row))
        ++gaps.back();
      else if (gaps.back() > 0)
        gaps.push_back(0);
    }
    CHECK(gaps.size() == static_cast<std::size_t>(e.blocks == 25 ? 6 : e.blocks == 100 ? 11 : 16));
    const auto [low, high] = std::minmax_element(gaps.begin(), gaps.end());
    CHECK(*high - *low <= 1);
    CHECK(gaps.front() >= gaps.back());
  }
}

TEST_CASE("the committed sample maps are exactly the presets") {
  for (const char* name : {"map1", "map2", "map3"}) {
    CAPTURE(name);
    const Grid committed =
        read_movingai_map(mapfkc::test::samples(std::string("maps/") + name + ".map"));
    CHECK(committed == warehouse_map(*warehouse_preset(name)));
  }
}

TEST_CASE("a general layout with an aisle width has the derived size") {
  const WarehouseLayout l = layout_with_aisle(3, 2, 4, 2, 2);
  CHECK(l.width == 1 + 4 * 2 + 3 * 4);
  CHECK(l.height == 3 * 2 + 2 * 2);
  const Grid g = warehouse_map(l);
  CHECK(find_blocks(g).count == 6);
  CHECK_FALSE(g.passable(3, 2));  // first block starts after the station column and one aisle
  CHECK(g.passable(2, 2));
}

TEST_CASE("blocks that do not fit are refused") {
  mapfkc::test::expect_input_error(
      [] {
        warehouse_map(WarehouseLayout{5, 5, 10, 2, 46, 24});
      },
      "do not fit");
  mapfkc::test::expect_input_error(
      [] {
        warehouse_map(WarehouseLayout{1, 1, 0, 2, 46, 24});
      },
      "block sizes positive");
}
