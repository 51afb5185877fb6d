// The map a foreign file names: lacam's `map_file=` is
// read when no map is given, relative to the solution; a given map of
// another name than the one lacam's header or a Tracker scenario names is
// warned about, through ImportOptions::warn (libraries never print).
#include <string>
#include <vector>

#include "import_checks.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/lacam_import.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using namespace mapfkc::import;
using namespace mapfkc::test;

namespace {

const std::string kMap = "type octile\nheight 2\nwidth 3\nmap\n...\n.@.\n";
const std::string kSteps = "solution=\n0:(0,0),\n1:(1,0),\n2:(2,0),\n";

Plan import_lacam(const std::filesystem::path& file, ImportOptions options) {
  return find_importer("lacam").read(file, options);
}

}  // namespace

TEST_CASE("named maps: lacam_map_file reads the header's map_file= only") {
  CHECK(lacam_map_file("agents=1\nmap_file=random-32-32-10.map\nsolver=lacam\n" + kSteps) ==
        "random-32-32-10.map");
  CHECK(lacam_map_file("map_file= maps/a b.map \r\n" + kSteps) == "maps/a b.map");
  CHECK_FALSE(lacam_map_file("agents=1\n" + kSteps));
  CHECK_FALSE(lacam_map_file("solution=\nmap_file=late.map\n0:(0,0),\n"));
  CHECK_FALSE(lacam_map_file("map_file=\n" + kSteps));
}

TEST_CASE("named maps: without --map, lacam's map_file= is the map, found from the solution") {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "runs");
  write_file(dir / "runs" / "grid.map", kMap);
  write_file(dir / "runs" / "plan.txt", "agents=1\nmap_file=grid.map\n" + kSteps);
  const Plan plan = import_lacam(dir / "runs" / "plan.txt", {});
  CHECK(plan.map.grid.width() == 3);
  CHECK(plan.map.file.filename() == "grid.map");
  CHECK(violation_types(plan).empty());
  // lacam writes the path it was given: its file name beside the solution will do.
  write_file(dir / "runs" / "deep.txt", "agents=1\nmap_file=assets/maps/grid.map\n" + kSteps);
  CHECK(import_lacam(dir / "runs" / "deep.txt", {}).map.grid.height() == 2);
  // A relative path as written, from the solution's folder.
  write_file(dir / "up.txt", "agents=1\nmap_file=runs/grid.map\n" + kSteps);
  CHECK(import_lacam(dir / "up.txt", {}).map.grid.width() == 3);

  write_file(dir / "lost.txt", "agents=1\nmap_file=lost.map\n" + kSteps);
  CHECK(contains(input_error([&] { import_lacam(dir / "lost.txt", {}); }),
                 "lost.txt: map_file: names the map lost.map, which is not at "));
  CHECK(contains(input_error([&] { import_lacam(dir / "lost.txt", {}); }),
                 "; give the map with --map FILE"));
  write_file(dir / "bare.txt", kSteps);
  CHECK(input_error([&] { import_lacam(dir / "bare.txt", {}); }) ==
        "--map: an imported lacam plan needs --map FILE (its header has no map_file=)");
  ImportOptions python;
  python.keyword_names = true;
  CHECK(input_error([&] { import_lacam(dir / "bare.txt", python); }) ==
        "map: an imported lacam plan needs map=FILE (its header has no map_file=)");
}

TEST_CASE("named maps: a given map of another name than the file names is warned about") {
  ScratchDir dir;
  write_file(dir / "grid.map", kMap);
  write_file(dir / "map3.map", kMap);
  write_file(dir / "plan.txt", "agents=1\nmap_file=grid.map\n" + kSteps);
  std::vector<std::string> warnings;
  ImportOptions options;
  options.warn = [&](const std::string& w) { warnings.push_back(w); };
  options.map = dir / "grid.map";
  import_lacam(dir / "plan.txt", options);
  CHECK(warnings.empty());
  options.map = dir / "map3.map";  // the given map wins; the mismatch is said
  const Plan plan = import_lacam(dir / "plan.txt", options);
  CHECK(plan.map.file.filename() == "map3.map");
  REQUIRE(warnings.size() == 1);
  CHECK(contains(warnings[0], "plan.txt names map_file=grid.map, the map given is "));
  CHECK(contains(warnings[0], "map3.map: the plan may not be of this map"));

  // A MAPF Tracker scenario names its map in every line.
  warnings.clear();
  write_file(dir / "grid-even-1.scen", "version 1\n0\tgrid.map\t3\t2\t0\t0\t2\t0\t2\n");
  write_file(dir / "plan.txt", "rr\n");
  options.scen = dir / "grid-even-1.scen";
  find_importer("tracker").read(dir / "plan.txt", options);
  REQUIRE(warnings.size() == 1);
  CHECK(contains(warnings[0], "grid-even-1.scen names the map grid.map, the map given is "));
  options.map = dir / "grid.map";
  warnings.clear();
  find_importer("tracker").read(dir / "plan.txt", options);
  CHECK(warnings.empty());
}
