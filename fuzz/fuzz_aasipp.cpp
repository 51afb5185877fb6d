// libFuzzer: the AA-SIPP-m log reader must refuse bad XML with
// InputError only, with and without a map of its own.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/import/aasipp_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  mapfkc::MapRef map;
  map.grid = mapfkc::Grid({"......", "......", "......", ".....@"});
  for (const std::optional<mapfkc::MapRef>& given :
       {std::optional<mapfkc::MapRef>(map), std::optional<mapfkc::MapRef>()}) {
    try {
      mapfkc::import::parse_aasipp_log(text, "fuzz.xml", given);
    } catch (const mapfkc::InputError&) {
    }
  }
  return 0;
}
