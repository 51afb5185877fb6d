// The importers' entry points refuse what format/file_io.hpp refuses: a
// FIFO for `--import auto` and a map larger than any valid one for `--map`.
#include <sys/stat.h>

#include <filesystem>

#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/map_file.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using namespace mapfkc::import;
using mapfkc::test::expect_input_error;
using mapfkc::test::ScratchDir;

TEST_CASE("--import auto refuses a FIFO instead of blocking on it") {
  ScratchDir dir;
  const std::filesystem::path fifo = dir / "plan.json";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  expect_input_error([&] { detect_importer(fifo); }, "is not a regular file");
}

TEST_CASE("a --map larger than any map within the limits is refused before it is read") {
  ScratchDir dir;
  const std::filesystem::path map = dir / "nul.map";
  mapfkc::test::write_file(map, "");
  std::filesystem::resize_file(map, std::uintmax_t{2} << 30);  // sparse: no disk, all NUL bytes
  expect_input_error([&] { read_map_file(map); }, "larger than any valid one");
}
