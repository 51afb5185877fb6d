#include <doctest/doctest.h>

#include "import_checks.hpp"
#include "mapfkc/import/map_file.hpp"

using namespace mapfkc;
using namespace mapfkc::import;
using namespace mapfkc::test;

TEST_CASE("map file: MovingAI, XML grid and libMultiRobotPlanning YAML give the same grid") {
  const MapRef movingai = read_map_file(import_data("import_grid.map"));
  const MapRef xml = read_map_file(import_data("ccbs/map.xml"));
  const MapRef yaml = read_map_file(import_data("libmrp/input.yaml"));
  CHECK_FALSE(movingai.embedded());
  CHECK(xml.embedded());
  CHECK(xml.grid == movingai.grid);
  CHECK(yaml.grid == movingai.grid);
  CHECK(map_file_kind("  type octile\n") == MapFileKind::movingai);
  CHECK(map_file_kind("<?xml version='1.0'?>") == MapFileKind::xml_grid);
  CHECK(map_file_kind("map:\n  dimensions: [1, 1]\n") == MapFileKind::lmrp_yaml);
}

TEST_CASE("map file: an XML file without a grid is refused") {
  CHECK(contains(input_error([] { read_map_file(import_data("aasipp/collide.xml")); }),
                 "needs a <root><map><grid>"));
}
