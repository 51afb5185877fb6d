// Shared by the fuzzers of planners' XML logs (Continuous-CBS, AA-SIPP-m):
// each reader must refuse bad XML with InputError only, with a map of the
// caller's and with the log's own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/map_ref.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::fuzz {

using XmlLogReader = Plan (*)(std::string_view text, const std::string& file,
                              const std::optional<MapRef>& map);

inline void read_xml_log(XmlLogReader read, const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  MapRef map;
  map.grid = Grid({"......", "......", "......", ".....@"});
  for (const std::optional<MapRef>& given : {std::optional<MapRef>(map), std::optional<MapRef>()}) {
    try {
      read(text, "fuzz.xml", given);
    } catch (const InputError&) {
    }
  }
}

}  // namespace mapfkc::fuzz
