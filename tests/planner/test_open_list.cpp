// OPEN against a reference: an ordered set of (f, -g, node) under random
// pushes, key updates, removals and pops, with pushes both straight after
// a pop (they fill the hole it left) and after other operations, keys in
// the bucket being popped, in later ones, below it and beyond the last.
// Every pop must return the reference's least, so a search sees the same
// order, and top() the tag last given with the least's key.
#include <doctest/doctest.h>

#include <cstdint>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "mapfkc/planner/open_list.hpp"

using mapfkc::planner::OpenList;

namespace {

struct Key {
  double f, g;
  std::int32_t node;
  std::uint32_t tag;  // not part of the order
  bool operator<(const Key& o) const {
    return std::tuple(f, -g, node) < std::tuple(o.f, -o.g, o.node);
  }
};

}  // namespace

TEST_CASE(
    "open list: pops in (f, larger g, smaller node) order through pushes, updates, removals") {
  for (const unsigned seed : {1U, 2U, 3U, 4U, 5U}) {
    std::mt19937 rng(seed);
    // Few distinct values, so that ties on f and on g are common.
    std::uniform_int_distribution<int> value(0, seed == 4 ? 3 : 40);
    // Seed 5: f also far beyond the calendar's buckets (1e4 s and up).
    const auto f_value = [&] {
      const double f = value(rng) * 0.5;
      if (seed != 5) return f;
      const int far = value(rng) % 4;
      return far == 0 ? 1e9 : far == 1 ? 1e4 + f : f;
    };
    std::uniform_int_distribution<int> op(0, 9);
    OpenList open;
    std::set<Key> reference;
    std::vector<Key> key_of;  // by node
    bool just_popped = false;
    int popped_then_pushed = 0;
    for (int step = 0; step < 20000; ++step) {
      const int o = op(rng);
      if (o < 5 || reference.empty()) {  // push a new node
        const auto node = static_cast<std::int32_t>(key_of.size());
        const Key k{f_value(), value(rng) * 0.25, node, static_cast<std::uint32_t>(rng())};
        key_of.push_back(k);
        open.push(node, k.f, k.g, k.tag);
        reference.insert(k);
        if (just_popped) ++popped_then_pushed;
        just_popped = false;
        continue;
      }
      // Some node in the list, picked at random.
      auto it = reference.begin();
      std::advance(it, std::uniform_int_distribution<std::size_t>(0, reference.size() - 1)(rng));
      const std::int32_t node = it->node;
      if (o == 5) {  // a new key for it
        reference.erase(it);
        Key& k = key_of[static_cast<std::size_t>(node)];
        k.f = f_value();
        k.g = value(rng) * 0.25;
        k.tag = static_cast<std::uint32_t>(rng());
        open.update(node, k.f, k.g, k.tag);
        reference.insert(k);
      } else if (o == 6) {
        reference.erase(it);
        open.remove(node);
        CHECK_FALSE(open.contains(node));
      } else {
        const OpenList::Top next = open.top();
        REQUIRE(next.node == reference.begin()->node);
        CHECK(next.tag == reference.begin()->tag);
        const std::int32_t top = open.pop();
        CHECK(top == reference.begin()->node);
        CHECK_FALSE(open.contains(top));
        reference.erase(reference.begin());
      }
      just_popped = o > 6;
      REQUIRE(open.size() == reference.size());
      CHECK(open.empty() == reference.empty());
    }
    while (!reference.empty()) {
      REQUIRE(open.pop() == reference.begin()->node);
      reference.erase(reference.begin());
    }
    CHECK(open.empty());
    CHECK(popped_then_pushed > 1000);  // the hole was filled by pushes often
  }
}
