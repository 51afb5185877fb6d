#include "mapfkc/format/instance.hpp"
#include "mapfkc/format/movingai.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using mapfkc::test::expect_input_error;
using mapfkc::test::ScratchDir;
using mapfkc::test::write_file;

TEST_CASE("a file that is no map does not get its first line printed") {
  ScratchDir dir;
  write_file(dir / "passwd", "root:x:0:0:root:/root:/bin/bash\n");
  try {
    read_movingai_map(dir / "passwd");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("root:x") == std::string::npos);
    CHECK(std::string(e.what()).find("not a MovingAI map") != std::string::npos);
  }
}

namespace {

void write_map(const std::filesystem::path& path) {
  write_file(path, "type octile\nheight 3\nwidth 4\nmap\n....\n.@..\n....\n");
}

}  // namespace

TEST_CASE(".scen errors name the line, not a JSON path") {
  ScratchDir dir;
  write_map(dir / "m.map");
  write_file(dir / "s.scen",
             "version 1\n0\tm.map\t4\t3\t0\t0\t3\t0\t3\n0\tm.map\t4\t3\t1\t1\t3\t2\t3\n");
  expect_input_error([&] { read_scen_instance(dir / "s.scen", ScenOptions{}); },
                     "s.scen: line 3: start (1, 1) is a blocked cell");
}

TEST_CASE("a .scen whose size disagrees with its map, or that names two maps, is refused") {
  ScratchDir dir;
  write_map(dir / "m.map");
  write_map(dir / "n.map");
  write_file(dir / "size.scen", "version 1\n0\tm.map\t5\t3\t0\t0\t3\t0\t3\n");
  expect_input_error([&] { read_scen_instance(dir / "size.scen", ScenOptions{}); },
                     "line 2: gives the map's size as 5x3, the map 'm.map' is 4x3");
  write_file(dir / "two.scen",
             "version 1\n0\tm.map\t4\t3\t0\t0\t3\t0\t3\n0\tn.map\t4\t3\t0\t2\t3\t2\t3\n");
  expect_input_error([&] { read_scen_instance(dir / "two.scen", ScenOptions{}); },
                     "line 3: names map 'n.map', line 2 names 'm.map'");
}

TEST_CASE("a map path that is not UTF-8 is refused when written into JSON, not an internal error") {
  ScratchDir dir;
  const std::filesystem::path map = dir / "m\xff.map";
  write_map(map);
  Instance instance;
  instance.map = map_ref_from_file(map);
  instance.agents.push_back({0, {0, 0}, 0, {3, 0}, std::nullopt});
  expect_input_error([&] { write_instance(instance, dir / "i.json"); }, "not valid UTF-8");
}

TEST_CASE(
    "the map reference is relative to the real folder when the output's folder is a symlink") {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "maps");
  std::filesystem::create_directories(dir / "elsewhere" / "deep");
  std::filesystem::create_directory_symlink(dir / "elsewhere" / "deep", dir / "far");
  write_map(dir / "maps" / "m.map");
  Instance instance;
  instance.map = map_ref_from_file(dir / "maps" / "m.map");
  instance.agents.push_back({0, {0, 0}, 0, {3, 0}, std::nullopt});
  write_instance(instance, dir / "far" / "i.json");
  const Instance back = read_instance(dir / "far" / "i.json");
  CHECK(back.map.grid.width() == 4);
}
