// libFuzzer: the Continuous-CBS log reader must refuse bad XML with
// InputError only, with and without a map of its own.
#include <cstddef>
#include <cstdint>

#include "mapfkc/import/ccbs_import.hpp"
#include "xml_log_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mapfkc::fuzz::read_xml_log(mapfkc::import::parse_ccbs_log, data, size);
  return 0;
}
