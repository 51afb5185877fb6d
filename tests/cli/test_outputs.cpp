// Outputs and inputs of every command, as a hostile user would try them:
// an output onto an input, stdout that cannot be written, empty or
// out-of-range values, FIFOs as inputs, outputs through symlinked folders.
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>

#include "run_command.hpp"
#include "test_support.hpp"

using mapfkc::test::check_refused;
using mapfkc::test::run_mapfkc;
using mapfkc::test::ScratchDir;
using mapfkc::test::slurp;
using mapfkc::test::write_file;
namespace fs = std::filesystem;

namespace {

bool one_error_line(const mapfkc::test::CommandResult& r) {
  return r.err.rfind("mapfkc: error: ", 0) == 0 &&
         std::count(r.err.begin(), r.err.end(), '\n') == 1;
}

// A copy of the demo instance and its map in `dir`, and its plan.
void plan_demo(const ScratchDir& dir) {
  fs::copy_file(mapfkc::test::samples("maps/map1.map"), dir / "map1.map");
  std::string instance = slurp(mapfkc::test::samples("instances/demo.json"));
  const std::size_t at = instance.find("../maps/map1.map");
  REQUIRE(at != std::string::npos);
  instance.replace(at, std::string("../maps/map1.map").size(), "map1.map");
  write_file(dir / "i.json", instance);
  REQUIRE(run_mapfkc("plan --instance i.json -o p.json", dir.path()).exit_code == 0);
}

}  // namespace

TEST_CASE("an output that is one of the command's inputs is refused and the input kept") {
  ScratchDir dir;
  plan_demo(dir);
  const std::string plan = slurp(dir / "p.json");
  const std::string instance = slurp(dir / "i.json");
  const std::string map = slurp(dir / "map1.map");
  fs::create_symlink("p.json", dir / "alias.json");
  write_file(dir / "s.txt", "agents=1\nmap_file=map1.map\nsolution=\n0:(0,0),\n1:(1,0),\n");
  const std::string solution = slurp(dir / "s.txt");
  for (const std::string args :
       {"validate p.json --report p.json", "validate p.json --report alias.json",
        "validate p.json --report ./map1.map", "plan --instance i.json -o i.json",
        "plan --instance i.json -o map1.map",
        "convert s.txt --import lacam --map map1.map --dt 1 -o s.txt", "chart p.json -o p.json"}) {
    CAPTURE(args);
    const auto r = run_mapfkc(args, dir.path());
    CHECK(r.exit_code == 2);
    CHECK(one_error_line(r));
  }
  CHECK(slurp(dir / "p.json") == plan);
  CHECK(slurp(dir / "i.json") == instance);
  CHECK(slurp(dir / "map1.map") == map);
  CHECK(slurp(dir / "s.txt") == solution);
}

TEST_CASE("a failed write to stdout is an error, not a success") {
  ScratchDir dir;
  plan_demo(dir);
  const std::string command = "cd '" + dir.path().string() + "' && '" + MAPFKC_BINARY +
                              "' validate p.json --format json >/dev/full 2>err.txt";
  const int status = std::system(command.c_str());
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  const std::string err = slurp(dir / "err.txt");
  CHECK(err.find("cannot write to standard output") != std::string::npos);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
}

TEST_CASE(
    "empty values, seeds past 2^64, too many agents and one file for two outputs are refused") {
  ScratchDir dir;
  plan_demo(dir);
  const std::string map1 = mapfkc::test::samples("maps/map1.map").string();
  for (const std::string& args :
       {std::string("plan --instance i.json -o ''"), std::string("plan --instance i.json --out="),
        std::string("validate p.json --report ''"),
        "generate instance --map '" + map1 + "' --agents 5 --seed 18446744073709551616 -o g.json",
        "generate instance --map '" + map1 + "' --agents 2000000 -o g.json",
        "bench --map '" + map1 + "' --agents 2 --instances 1 --csv same.png --plot same.png",
        std::string("demo --size 1x1 --out d")}) {
    CAPTURE(args);
    const auto r = run_mapfkc(args, dir.path());
    CHECK(r.exit_code == 2);
    CHECK(one_error_line(r));
    CHECK(r.out.empty());
  }
  CHECK_FALSE(fs::exists(dir / "g.json"));
  CHECK_FALSE(fs::exists(dir / "same.png"));
  CHECK_FALSE(fs::exists(dir / "d" / "plan.json"));
}

TEST_CASE("a FIFO as the plan or as the map a plan names is refused, not waited on") {
  ScratchDir dir;
  plan_demo(dir);
  REQUIRE(::mkfifo((dir / "fifo.json").c_str(), 0600) == 0);
  auto r = run_mapfkc("validate fifo.json", dir.path());
  check_refused(r, "not a regular file");
  fs::rename(dir / "map1.map", dir / "map1.real");
  REQUIRE(::mkfifo((dir / "map1.map").c_str(), 0600) == 0);
  r = run_mapfkc("validate p.json", dir.path());
  check_refused(r, "not a regular file");
}

TEST_CASE("demo reads a .scen as a scenario") {
  ScratchDir dir;
  plan_demo(dir);
  write_file(dir / "x.scen", "version 1\n0\tmap1.map\t24\t46\t0\t0\t0\t0\t0\n");
  const auto r = run_mapfkc("demo --instance x.scen --out d", dir.path());
  check_refused(r, "x.scen: line 2");  // a .scen error, not a JSON one
}

TEST_CASE("a plan written into a symlinked folder names its map so that it reads back") {
  ScratchDir dir;
  plan_demo(dir);
  fs::create_directories(dir / "elsewhere" / "deep");
  fs::create_directory_symlink(dir / "elsewhere" / "deep", dir / "far");
  REQUIRE(run_mapfkc("plan --instance i.json -o far/p.json", dir.path()).exit_code == 0);
  CHECK(run_mapfkc("validate far/p.json", dir.path()).exit_code == 0);
}

TEST_CASE("bytes that are not UTF-8 in a lacam header or a file name are no internal error") {
  ScratchDir dir;
  plan_demo(dir);
  write_file(dir / "s.txt",
             "agents=1\nmap_file=m\xff.map\nsolver=lac\xffm\nsolution=\n0:(0,0),\n1:(1,0),\n");
  auto r = run_mapfkc("convert s.txt --import lacam --map map1.map --dt 1 -o p2.json", dir.path());
  CHECK(r.exit_code != 3);
  // The map named is not the one given: said with the name escaped.
  CHECK(r.err.find("names map_file=m\\xff.map, the map given is map1.map") != std::string::npos);
  if (r.exit_code == 0) CHECK(run_mapfkc("validate p2.json", dir.path()).exit_code != 3);
  fs::copy_file(dir / "map1.map", dir / "m\xff.map");
  r = run_mapfkc("convert s.txt --import lacam --map 'm\xff.map' --dt 1 -o p3.json", dir.path());
  CHECK(r.exit_code == 2);
  CHECK(one_error_line(r));
  CHECK(r.err.find("\\xff") != std::string::npos);  // escaped where echoed
  CHECK(r.err.find("not valid UTF-8") != std::string::npos);
}
