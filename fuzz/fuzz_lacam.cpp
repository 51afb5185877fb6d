// libFuzzer: the lacam/pibt2 solution importer must refuse bad text with
// InputError only, on a small fixed map.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/import/lacam_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mapfkc::MapRef map;
  map.grid = mapfkc::Grid({"........", "..@@....", "........", "....@...", "........"});
  try {
    mapfkc::import::parse_lacam_solution(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.txt", map, 1.0);
  } catch (const mapfkc::InputError&) {
  }
  return 0;
}
