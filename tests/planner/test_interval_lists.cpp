// The reservation table's storage: every cell's list reads as a plain sorted
// merge of what was inserted into it, whatever room the lists borrowed from
// their neighbours, grew at the array's end or got again all at once.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <vector>

#include "mapfkc/planner/interval_lists.hpp"

using namespace mapfkc::planner;

namespace {

// The merge the table promises: overlapping or touching (within kTimeEps)
// intervals become one.
void reference_insert(std::vector<TimeInterval>& list, TimeInterval add) {
  std::vector<TimeInterval> next;
  for (const TimeInterval& r : list) {
    if (r.end < add.begin - kTimeEps || r.begin > add.end + kTimeEps) {
      next.push_back(r);
    } else {
      add = {std::min(add.begin, r.begin), std::max(add.end, r.end)};
    }
  }
  next.push_back(add);
  std::sort(next.begin(), next.end(),
            [](const TimeInterval& a, const TimeInterval& b) { return a.begin < b.begin; });
  list = next;
}

void check_all(const IntervalLists& lists, const std::vector<std::vector<TimeInterval>>& reference,
               const std::vector<int>& holds) {
  for (std::size_t c = 0; c < reference.size(); ++c) {
    const auto got = lists.of(c);
    REQUIRE(got.size() == reference[c].size());
    for (std::size_t i = 0; i < got.size(); ++i) REQUIRE(got[i] == reference[c][i]);
    REQUIRE(lists.held(c) == (holds[c] > 0));
  }
}

}  // namespace

TEST_CASE("interval lists: each cell reads as its own sorted merge, through every way of growing") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> at(0.0, 200.0);
  // Cells of three kinds: a busy run (its lists fill and borrow from each
  // other until none near has room), the last cell (it grows the array),
  // and the rest, touched now and then; wide intervals merge lists down.
  for (const std::size_t cells : {1u, 2u, 5u, 300u, 2000u}) {
    IntervalLists lists(cells);
    CHECK(lists.cells() == cells);
    std::vector<std::vector<TimeInterval>> reference(cells);
    std::vector<int> holds(cells, 0);
    for (int k = 0; k < 6000; ++k) {
      const unsigned pick = rng() % 10;
      std::size_t cell = rng() % cells;
      if (pick < 5) cell = std::min<std::size_t>(cells - 1, 100 + rng() % 90);  // the busy run
      if (pick == 5) cell = cells - 1;
      if (pick == 9) {  // a hold taken or given back
        const int delta = holds[cell] > 0 && rng() % 2 ? -1 : +1;
        lists.hold(cell, delta);
        holds[cell] += delta;
      } else {
        const double begin = at(rng);
        const double length = k % 500 < 450 ? 0.05 : 12.0;  // mostly narrow, then a few wide
        const TimeInterval add{begin, begin + length};
        lists.insert(cell, add);
        reference_insert(reference[cell], add);
      }
      if (k % 97 == 0) check_all(lists, reference, holds);
    }
    check_all(lists, reference, holds);
  }
}

TEST_CASE("interval lists: touching intervals merge, a hold does not change the list") {
  IntervalLists lists(3);
  lists.insert(1, {5, 6});
  lists.insert(1, {1, 2});
  lists.hold(1, +1);
  lists.insert(1, {8, 9});
  CHECK(lists.of(1).size() == 3);
  CHECK(lists.held(1));
  lists.insert(1, {2, 3});      // touches [1, 2]
  lists.insert(1, {5.5, 8.5});  // bridges two
  REQUIRE(lists.of(1).size() == 2);
  CHECK(lists.of(1)[0] == TimeInterval{1, 3});
  CHECK(lists.of(1)[1] == TimeInterval{5, 9});
  lists.hold(1, -1);
  CHECK_FALSE(lists.held(1));
  CHECK(lists.of(1).size() == 2);
  CHECK(lists.of(0).empty());
  CHECK(lists.of(2).empty());
  lists.prefetch(0);  // empty lists may be hinted too
  lists.prefetch(1);
}

TEST_CASE(
    "interval lists: a share whose room lies at the far end of the block still gives the "
    "growing cell its place") {
  // 128 lists of one interval each, all full but the last, which keeps 100
  // places free after its intervals merged into one. The first cell's
  // second interval finds no room among its 64 neighbours, so the block
  // shares its room out; by length the first cell's part of it is less than
  // a place, and only the place a share owes the growing cell holds it.
  const std::size_t cells = 128;
  IntervalLists lists(cells);
  std::vector<std::vector<TimeInterval>> reference(cells);
  const auto add = [&](std::size_t cell, TimeInterval interval) {
    lists.insert(cell, interval);
    reference_insert(reference[cell], interval);
  };
  for (std::size_t c = 0; c < cells; ++c) add(c, {0, 1});
  for (int k = 1; k <= 100; ++k) add(cells - 1, {2.0 * k, 2.0 * k + 1});
  add(cells - 1, {0, 500});  // the last list merges into one
  const std::vector<int> no_holds(cells, 0);
  check_all(lists, reference, no_holds);
  add(0, {5, 6});
  check_all(lists, reference, no_holds);
  for (int k = 0; k < 200; ++k) add(k % 3 == 0 ? 0 : 1 + k % 64, {10.0 + 2 * k, 11.0 + 2 * k});
  check_all(lists, reference, no_holds);
}
