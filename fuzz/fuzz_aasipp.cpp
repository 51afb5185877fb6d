// libFuzzer: the AA-SIPP-m log reader must refuse bad XML with
// InputError only, with and without a map of its own.
#include <cstddef>
#include <cstdint>

#include "mapfkc/import/aasipp_import.hpp"
#include "xml_log_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mapfkc::fuzz::read_xml_log(mapfkc::import::parse_aasipp_log, data, size);
  return 0;
}
