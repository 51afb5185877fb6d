// libFuzzer: the League of Robot Runners importer must refuse bad JSON and
// bad action strings (all three generations) with InputError only, and
// whatever it reads (tasks, events, schedules) the validator judges
// without failing.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "huge_counts.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/import/lorr_import.hpp"
#include "mapfkc/validator/validator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mapfkc::MapRef map;
  map.grid = mapfkc::Grid({"E...S", ".@T..", ".....", "@...E"});
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (mapfkc::fuzz::has_huge_count(text)) return 0;
  for (mapfkc::import::LorrPaths paths :
       {mapfkc::import::LorrPaths::actual, mapfkc::import::LorrPaths::planner}) {
    try {
      const mapfkc::Plan plan =
          mapfkc::import::parse_lorr_output(text, "fuzz.json", map, 1.0, paths);
      (void)mapfkc::validator::validate(plan);
    } catch (const mapfkc::InputError&) {
    }
  }
  return 0;
}
