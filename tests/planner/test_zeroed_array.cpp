// The lazily backed array under the search's slots: zero until written,
// zero again after reset, and memory only for the pages written.
#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>
#include <fstream>

#include "mapfkc/planner/zeroed_array.hpp"

using mapfkc::planner::ZeroedArray;

namespace {

struct alignas(64) Line {
  std::uint64_t a, b;
  double c[6];
};

// Resident memory of this process in bytes (Linux).
std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * 4096;
}

}  // namespace

TEST_CASE("zeroed array: zero until written, zero again after reset, larger when asked") {
  using Backing = ZeroedArray<Line>::Backing;
  for (const Backing backing : {Backing::mapping, Backing::pages}) {
    CAPTURE(static_cast<int>(backing));
    ZeroedArray<Line> array;
    CHECK(array.size() == 0);
    array.reset(100000, backing);
    REQUIRE(array.size() == 100000);
    CHECK(array.backing() == backing);
    for (std::size_t i = 0; i < array.size(); i += 997) {
      CHECK(array[i].a == 0);
      CHECK(array[i].c[5] == 0.0);
    }
    array[0].a = 1;
    array[99999].c[5] = 2.5;
    array[4096].b = 3;
    CHECK(array[0].a == 1);
    CHECK(array[99999].c[5] == 2.5);
    CHECK(array[4096].b == 3);
    REQUIRE(array.find(4096) != nullptr);
    CHECK(array.find(4096)->b == 3);
    array.reset(100000, backing);
    CHECK(array[0].a == 0);
    CHECK(array[99999].c[5] == 0.0);
    CHECK(array[4096].b == 0);
    array.reset(300000, backing);
    REQUIRE(array.size() == 300000);
    array[299999].a = 7;
    CHECK(array[299999].a == 7);
    CHECK(array[150000].a == 0);
    array.reset(0);
    CHECK(array.size() == 0);
  }
}

TEST_CASE("zeroed array: the fallback makes a page only where a value is written") {
  ZeroedArray<Line> array;
  array.reset(10 * ZeroedArray<Line>::kPageSize, ZeroedArray<Line>::Backing::pages);
  const std::size_t page = ZeroedArray<Line>::kPageSize;
  CHECK(array.find(0) == nullptr);  // looking makes nothing
  CHECK(array.find(3 * page + 5) == nullptr);
  array[3 * page + 5].a = 9;
  REQUIRE(array.find(3 * page + 5) != nullptr);
  CHECK(array.find(3 * page + 5)->a == 9);
  CHECK(array.find(3 * page)->a == 0);  // the rest of that page: zero
  CHECK(array.find(4 * page) == nullptr);
  CHECK(array.find(2 * page + page - 1) == nullptr);
}

TEST_CASE("zeroed array: memory follows the pages written, not the size") {
  ZeroedArray<Line> array;
  array.reset(std::size_t{1} << 24);  // 1 GiB of address space
  const std::size_t before = resident_bytes();
  // 200 values a 64th of the array apart: 200 pages.
  for (std::size_t i = 0; i < 200; ++i) array[i * (array.size() / 256)].a = i + 1;
  const std::size_t grown = resident_bytes() - before;
  CHECK(grown < std::size_t{16} << 20);
  for (std::size_t i = 0; i < 200; ++i) CHECK(array[i * (array.size() / 256)].a == i + 1);
}
