// libFuzzer: libMultiRobotPlanning's input and schedule YAML readers must
// refuse bad text with InputError only, on a small fixed map.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/import/libmrp_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  mapfkc::MapRef map;
  map.grid = mapfkc::Grid({".....", ".@.@.", "....."});
  const std::vector<mapfkc::import::LmrpAgent> agents{{"agent0", {0, 0}, {4, 0}},
                                                      {"agent1", {4, 2}, {0, 2}}};
  try {
    mapfkc::import::parse_lmrp_schedule(text, "fuzz.yaml", map, agents, 1.0);
  } catch (const mapfkc::InputError&) {
  }
  try {
    mapfkc::import::parse_lmrp_input(text, "fuzz.yaml");
  } catch (const mapfkc::InputError&) {
  }
  return 0;
}
