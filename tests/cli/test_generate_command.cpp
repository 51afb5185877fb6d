#include "mapfkc/format/instance.hpp"
#include "mapfkc/format/movingai.hpp"
#include "run_command.hpp"
#include "test_support.hpp"

using mapfkc::test::check_refused;
using mapfkc::test::run_mapfkc;
using mapfkc::test::ScratchDir;

TEST_CASE("generate map writes the presets and the general form") {
  ScratchDir dir;
  auto r = run_mapfkc("generate map --preset map2 -o m2.map", dir.path());
  REQUIRE(r.exit_code == 0);
  const mapfkc::Grid g = mapfkc::read_movingai_map(dir / "m2.map");
  CHECK(g.width() == 142);
  CHECK(g.height() == 46);
  CHECK(mapfkc::test::slurp(dir / "m2.map") ==
        mapfkc::test::slurp(mapfkc::test::samples("maps/map2.map")));
  r = run_mapfkc("generate map --blocks 3x2 --block-size 4x2 --aisle 2 -o g.map", dir.path());
  REQUIRE(r.exit_code == 0);
  CHECK(mapfkc::read_movingai_map(dir / "g.map").width() == 21);
  r = run_mapfkc("generate map --blocks 30x2 --block-size 4x2 --size 20x10 -o bad.map", dir.path());
  check_refused(r, "do not fit", {dir / "bad.map"});
}

TEST_CASE("generate instance writes distinct starts and goals, the same bytes for the same seed") {
  ScratchDir dir;
  const std::string map = (std::filesystem::path(MAPFKC_SAMPLES) / "maps" / "map2.map").string();
  auto r =
      run_mapfkc("generate instance --map " + map + " --agents 60 --seed 3 -o a.json", dir.path());
  REQUIRE(r.exit_code == 0);
  r = run_mapfkc("generate instance --map " + map + " --agents 60 --seed 3 -o b.json", dir.path());
  REQUIRE(r.exit_code == 0);
  CHECK(mapfkc::test::slurp(dir / "a.json") == mapfkc::test::slurp(dir / "b.json"));
  const mapfkc::Instance i = mapfkc::read_instance(dir / "a.json");
  CHECK(i.agents.size() == 60);  // read_instance refuses shared starts or goals
  r = run_mapfkc(
      "generate instance --map " + map + " --agents 5 --v-max 3 --a-max 1.5 --d-max 1.5 -o c.json",
      dir.path());
  REQUIRE(r.exit_code == 0);
  CHECK(mapfkc::read_instance(dir / "c.json").model.v_max == 3.0);
}

TEST_CASE("generate refuses bad input with exit 2 and leaves no file") {
  ScratchDir dir;
  auto r = run_mapfkc("generate instance --map missing.map --agents 3 -o x.json", dir.path());
  check_refused(r, "missing.map");
  r = run_mapfkc("generate instance --map " + mapfkc::test::samples("maps/map1.map").string() +
                     " --agents 3 --radius -1 -o x.json",
                 dir.path());
  CHECK(r.exit_code == 2);
  r = run_mapfkc("generate map --preset map1 -o no/such/folder/m.map", dir.path());
  check_refused(r, "no/such/folder/m.map");
  CHECK_FALSE(std::filesystem::exists(dir / "x.json"));
}

TEST_CASE("generate instance --format scen writes the lengths it wrote before, byte for byte") {
  // The golden file was written by the Dijkstra version of the optimal-length
  // column; the A* search gives the same bytes.
  ScratchDir dir;
  const std::string map = mapfkc::test::samples("maps/map2.map").string();
  const auto r = run_mapfkc(
      "generate instance --map " + map + " --agents 50 --seed 3 --format scen -o map2.scen",
      dir.path());
  REQUIRE(r.exit_code == 0);
  CHECK(mapfkc::test::slurp(dir / "map2.scen") ==
        mapfkc::test::slurp(mapfkc::test::data("generate/map2_50_seed3.scen")));
}

TEST_CASE("generate's messages: the map size asked for, an empty value that is not a file") {
  ScratchDir dir;
  // Issue 26, item 24: this said "map size 8193x8193", a capped stand-in.
  auto r = run_mapfkc("generate map --blocks 1000000x1000000 --block-size 5x2 --aisle 2 -o b.map",
                      dir.path());
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("make a 7000003x4000002 map, above the limit of 8192 cells a side") !=
        std::string::npos);
  CHECK(r.err.find("8193") == std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "b.map"));
  // --agents takes a number: the empty-value message does not ask for a file.
  r = run_mapfkc("generate instance --map " + mapfkc::test::samples("maps/map1.map").string() +
                     " --agents '' -o x.json",
                 dir.path());
  check_refused(r, "--agents: the value is empty (give a value or leave the option out)");
  CHECK(r.err.find("file name") == std::string::npos);
}

TEST_CASE("generate instance --radius above 0.5: fitting endpoints, or exit 2 saying why") {
  ScratchDir dir;
  REQUIRE(run_mapfkc("generate map --blocks 6x4 --block-size 4x2 --aisle 3 -o b3.map", dir.path())
              .exit_code == 0);
  REQUIRE(run_mapfkc("generate map --blocks 6x4 --block-size 4x2 --aisle 1 -o b1.map", dir.path())
              .exit_code == 0);
  auto r = run_mapfkc("generate instance --map b3.map --agents 30 --radius 0.7 --seed 4 -o i.json",
                      dir.path());
  REQUIRE(r.exit_code == 0);
  const mapfkc::Instance i = mapfkc::read_instance(dir / "i.json");
  CHECK(i.agents.size() == 30);
  CHECK(i.model.radius_m == 0.7);
  r = run_mapfkc("plan --instance i.json -o p.json", dir.path());
  CHECK(r.exit_code == 0);
  CHECK(run_mapfkc("validate p.json", dir.path()).exit_code == 0);

  r = run_mapfkc("generate instance --map b3.map --agents 60 --radius 0.7 -o crowded.json",
                 dir.path());
  check_refused(r, "of 60 agents of radius 0.7 m", {dir / "crowded.json"});
  CHECK(r.err.find("could place ") != std::string::npos);
  r = run_mapfkc("generate instance --map b1.map --agents 5 --radius 0.8 -o narrow.json",
                 dir.path());
  check_refused(r, "the widest radius the map admits is 0.707107 m", {dir / "narrow.json"});
}
