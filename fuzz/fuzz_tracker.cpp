// libFuzzer: the MAPF Tracker importer (results CSV or plain run-length
// lines) must refuse bad text with InputError only.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "huge_counts.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/import/tracker_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (mapfkc::fuzz::has_huge_count(text)) return 0;
  mapfkc::MapRef map;
  map.grid = mapfkc::Grid({"E...S", ".@T..", ".....", "@...E"});
  std::vector<mapfkc::ScenEntry> scen(3);
  for (int i = 0; i < 3; ++i) {
    scen[static_cast<std::size_t>(i)].start = {i, 2};
    scen[static_cast<std::size_t>(i)].goal = {i + 1, 3};
  }
  try {
    mapfkc::import::parse_tracker_solution(text, "fuzz.csv", map, scen,
                                           {std::nullopt, "x-even-1.scen"}, 1.0);
  } catch (const mapfkc::InputError&) {
  }
  return 0;
}
