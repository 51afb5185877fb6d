// `mapfkc bench -j`, `--shard` and `--merge` on a grid small enough for a
// unit test: 2 instances of 6 agents on Map1, two heuristics at two steps
// and one fixed speed, 10 runs.
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "test_support.hpp"

using mapfkc::test::check_refused;
using mapfkc::test::run_mapfkc;
using mapfkc::test::ScratchDir;
using mapfkc::test::slurp;

namespace {

std::string small_grid() {
  return "bench --map '" + mapfkc::test::samples("maps/map1.map").string() +
         "' --agents 6 --instances 2 --speed-steps 0.5,1 --heuristics h1,h2 --fixed-speeds 1";
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The CSV's lines with the runtime_s column (the 10th) blanked: the only
// column that depends on the machine.
std::vector<std::string> without_runtime(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const std::string& line : lines) {
    std::size_t start = 0;
    for (int i = 0; i < 9; ++i) start = line.find(',', start) + 1;
    const std::size_t end = line.find(',', start);
    out.push_back(line.substr(0, start) + line.substr(end));
  }
  return out;
}

std::vector<std::string> csv_without_runtime(const std::filesystem::path& path) {
  return without_runtime(lines_of(slurp(path)));
}

}  // namespace

TEST_CASE("bench -j 2 gives the rows of -j 1, in the same order") {
  ScratchDir dir;
  REQUIRE(run_mapfkc(small_grid() + " -j 1 --csv one.csv", dir.path()).exit_code == 0);
  REQUIRE(run_mapfkc(small_grid() + " -j 2 --csv two.csv", dir.path()).exit_code == 0);
  const auto one = csv_without_runtime(dir.path() / "one.csv");
  CHECK(one.size() == 11);  // header and 10 runs
  CHECK(one == csv_without_runtime(dir.path() / "two.csv"));
}

TEST_CASE("the shards of the grid, concatenated in order, are the whole grid") {
  ScratchDir dir;
  REQUIRE(run_mapfkc(small_grid() + " --csv whole.csv", dir.path()).exit_code == 0);
  std::vector<std::string> joined;
  for (int k = 1; k <= 3; ++k) {
    const std::string csv = "shard" + std::to_string(k) + ".csv";
    const auto r = run_mapfkc(
        small_grid() + " -j 2 --shard " + std::to_string(k) + "/3 --csv " + csv, dir.path());
    REQUIRE(r.exit_code == 0);
    const auto lines = lines_of(slurp(dir.path() / csv));
    REQUIRE(lines.size() >= 2);  // every shard writes its own header
    joined.insert(joined.end(), lines.begin() + (k == 1 ? 0 : 1), lines.end());
  }
  CHECK(without_runtime(joined) == csv_without_runtime(dir.path() / "whole.csv"));

  SUBCASE("--merge writes that concatenation and plots it") {
    const auto r = run_mapfkc(
        "bench --merge shard1.csv shard2.csv shard3.csv --csv merged.csv --plot merged.png",
        dir.path());
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("10 runs: 10 solved, 0 infeasible") != std::string::npos);
    CHECK(lines_of(slurp(dir.path() / "merged.csv")) == joined);
    CHECK(std::filesystem::file_size(dir.path() / "merged.png") > 1000);
  }
}

TEST_CASE("bad --shard values exit 2 naming the flag, before any run") {
  ScratchDir dir;
  for (const char* shard : {"0/2", "3/2", "1/0", "2", "1/", "/2", "-1/2", "1/2/3", "a/b"}) {
    CAPTURE(shard);
    const auto r = run_mapfkc(small_grid() + " --shard '" + shard + "' --csv out.csv", dir.path());
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--shard") != std::string::npos);
    CHECK(lines_of(r.err).size() == 1);
    CHECK_FALSE(std::filesystem::exists(dir.path() / "out.csv"));
  }
}

TEST_CASE("--merge refuses a malformed CSV with its file and line, and writes nothing") {
  ScratchDir dir;
  REQUIRE(run_mapfkc(small_grid() + " --shard 1/2 --csv good.csv", dir.path()).exit_code == 0);
  const std::string good = slurp(dir.path() / "good.csv");
  const std::size_t row2 = good.find('\n', good.find('\n') + 1) + 1;  // the second data row
  struct Case {
    std::string text, where;
  };
  const Case cases[] = {
      {"", "line 1"},
      {"map,agents\n", "line 1, column 1"},
      {good.substr(0, row2) + "map1.map,6,0\n", "line 3, column 1"},
      {good.substr(0, row2) + "map1.map,6,0,1,walking,h1,0.5,,1,0.1,1,1,1,1,0\n",
       "line 3, column 16"},
      {good.substr(0, row2) + "map1.map,six,0,1,fixed,,,1,1,0.1,1,1,1,1,0\n", "line 3, column 10"},
      {good.substr(0, row2) + "map1.map,6,0,1,fixed,,,1,yes,0.1,1,1,1,1,0\n", "line 3, column 26"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.text);
    mapfkc::test::write_file(dir.path() / "bad.csv", c.text);
    const auto r = run_mapfkc("bench --merge good.csv bad.csv --csv all.csv", dir.path());
    check_refused(r, "bad.csv: " + c.where, {dir.path() / "all.csv"});
  }
}

TEST_CASE("--merge and --map exclude each other, and bench without --map says so") {
  ScratchDir dir;
  CHECK(run_mapfkc("bench --merge a.csv --map m.map", dir.path()).exit_code == 2);
  const auto r = run_mapfkc("bench --agents 5", dir.path());
  check_refused(r, "--map");
}

namespace {

const std::string kHeader =
    "map,agents,instance,seed,mode,heuristic,speed_step,fixed_speed,solved,runtime_s,sum_of_costs,"
    "makespan,expansions,valid,violations\n";

/// The rows of instances [first, last) of a grid, as bench writes them:
/// per instance, each step x heuristic, then each fixed speed.
std::string grid_rows(const std::string& map, int agents, std::uint64_t seed, int first, int last,
                      const std::vector<std::string>& steps, const std::vector<std::string>& fixed,
                      const std::string& valid = "1") {
  std::string out;
  for (int k = first; k < last; ++k) {
    const std::string head = map + "," + std::to_string(agents) + "," + std::to_string(k) + "," +
                             std::to_string(seed + k);
    for (const std::string& step : steps) {
      for (const char* h : {"h1", "h2"})
        out += head + ",kinematic," + h + "," + step + ",,1,0.5,10,5,100," + valid + ",0\n";
    }
    for (const std::string& v : fixed)
      out += head + ",fixed,,," + v + ",1,0.5,12,6,90," + valid + ",0\n";
  }
  return out;
}

}  // namespace

TEST_CASE(
    "bench writes map names with commas, quotes and line breaks RFC 4180-quoted; --merge reads "
    "them") {
  ScratchDir dir;
  // A copy of Map1 whose name holds a comma, quotes and a line break.
  const std::string name = "we,ird \"map\"\nname.map";
  std::filesystem::copy_file(mapfkc::test::samples("maps/map1.map"), dir / name);
  const auto r = run_mapfkc(
      "bench --map \"$(printf 'we,ird \"map\"\\nname.map')\" --agents 2 --speed-steps 1 "
      "--heuristics h1 --fixed-speeds 1 --csv out.csv",
      dir.path());
  REQUIRE(r.exit_code == 0);
  const std::string csv = slurp(dir / "out.csv");
  CHECK(csv.find("\n\"we,ird \"\"map\"\"\nname.map\",2,0,1,kinematic,h1,1,,") != std::string::npos);
  const auto merged = run_mapfkc("bench --merge out.csv --csv again.csv", dir.path());
  CHECK(merged.exit_code == 0);
  CHECK(merged.out.find("2 runs: 2 solved") != std::string::npos);
  CHECK(slurp(dir / "again.csv") == csv);
  // Quoting that bench never writes is refused with its line and column.
  mapfkc::test::write_file(dir / "open.csv",
                           kHeader + "\"map1.map,2,0,1,fixed,,,1,1,0.5,12,6,90,1,0\n");
  auto bad = run_mapfkc("bench --merge open.csv --csv x.csv", dir.path());
  check_refused(bad, "open.csv: line 2, column 1: a quoted field is not closed");
  mapfkc::test::write_file(dir / "stray.csv",
                           kHeader + "map\"1.map,2,0,1,fixed,,,1,1,0.5,12,6,90,1,0\n");
  bad = run_mapfkc("bench --merge stray.csv --csv x.csv", dir.path());
  check_refused(bad, "stray.csv: line 2, column 4: a quote inside an unquoted field",
                {dir / "x.csv"});
}

TEST_CASE("--merge refuses a shard given twice, naming both files") {
  ScratchDir dir;
  const std::string part1 = kHeader + grid_rows("m.map", 4, 1, 0, 2, {"0.5", "1"}, {"1"});
  const std::string part2 = kHeader + grid_rows("m.map", 4, 1, 2, 4, {"0.5", "1"}, {"1"});
  mapfkc::test::write_file(dir / "a.csv", part1);
  mapfkc::test::write_file(dir / "b.csv", part2);
  mapfkc::test::write_file(dir / "copy.csv", part1);
  CHECK(run_mapfkc("bench --merge a.csv b.csv --csv all.csv", dir.path()).exit_code == 0);
  CHECK(slurp(dir / "all.csv") == kHeader + grid_rows("m.map", 4, 1, 0, 4, {"0.5", "1"}, {"1"}));
  std::filesystem::remove(dir / "all.csv");
  auto r = run_mapfkc("bench --merge a.csv b.csv a.csv --csv all.csv", dir.path());
  check_refused(r, "a.csv: is given twice to --merge (also as a.csv)");
  r = run_mapfkc("bench --merge a.csv b.csv copy.csv --csv all.csv", dir.path());
  check_refused(r,
                "copy.csv: line 2: repeats the run m.map instance 0 kinematic h1 step 0.5 of "
                "a.csv line 2: the same shard given twice?",
                {dir / "all.csv"});
}

TEST_CASE("--merge refuses shards of two configurations, naming what differs") {
  ScratchDir dir;
  mapfkc::test::write_file(dir / "a.csv",
                           kHeader + grid_rows("m.map", 4, 1, 0, 3, {"0.5", "1"}, {"1"}));
  struct Case {
    std::string rows, message;
  };
  const Case cases[] = {
      {grid_rows("m.map", 4, 7, 3, 6, {"0.5", "1"}, {"1"}), "--seed 7 in b.csv, --seed 1 in a.csv"},
      {grid_rows("m.map", 6, 1, 3, 6, {"0.5", "1"}, {"1"}),
       "m.map with 6 agents in b.csv, 4 in a.csv"},
      {grid_rows("m.map", 4, 1, 3, 6, {"0.5"}, {"1"}), "speed steps 0.5,1 in a.csv, 0.5 in b.csv"},
      {grid_rows("m.map", 4, 1, 3, 6, {"0.5", "1"}, {"1", "2"}),
       "fixed speeds 1 in a.csv, 1,2 in b.csv"},
      // A shard of a single cut instance: its runs are checked one by one.
      {grid_rows("m.map", 4, 1, 3, 4, {"0.25"}, {}),
       "h1 step 0.25 in b.csv; the instances of a.csv run speed steps 0.5,1 x heuristics h1,h2 "
       "and fixed speeds 1"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.message);
    mapfkc::test::write_file(dir / "b.csv", kHeader + c.rows);
    const auto r = run_mapfkc("bench --merge a.csv b.csv --csv all.csv", dir.path());
    check_refused(r,
                  "b.csv: comes from another bench configuration than the CSVs before it (" +
                      c.message + "); merge the shards of one grid",
                  {dir / "all.csv"});
  }
}

TEST_CASE("--merge accepts trailing blank lines, not blank lines between rows") {
  ScratchDir dir;
  const std::string rows = grid_rows("m.map", 4, 1, 0, 1, {"1"}, {"1"});
  mapfkc::test::write_file(dir / "a.csv", kHeader + rows + "\n\r\n\n");
  auto r = run_mapfkc("bench --merge a.csv --csv all.csv", dir.path());
  CHECK(r.exit_code == 0);
  CHECK(slurp(dir / "all.csv") == kHeader + rows);
  mapfkc::test::write_file(dir / "gap.csv", kHeader + "\n" + rows);
  r = run_mapfkc("bench --merge gap.csv --csv gap_all.csv", dir.path());
  check_refused(r, "gap.csv: line 2, column 1: expected 15 comma-separated fields, found 1");
}

TEST_CASE("bench names a run's settings with their labels") {
  // Issue 26, item 24: these read "fixed  02" and "kinematic h2 0.50".
  ScratchDir dir;
  mapfkc::test::write_file(dir / "a.csv",
                           kHeader + grid_rows("m.map", 4, 1, 0, 1, {"0.5"}, {"2"}, "0"));
  const auto r = run_mapfkc("bench --merge a.csv", dir.path());
  CHECK(r.exit_code == 0);
  CHECK(
      r.err.find("infeasible plan: m.map instance 0 seed 1 kinematic h2 step 0.5: 0 violations") !=
      std::string::npos);
  CHECK(r.err.find("infeasible plan: m.map instance 0 seed 1 fixed speed 2: 0 violations") !=
        std::string::npos);
}

TEST_CASE(
    "--merge reads the executor's rows (mode execute) as it reads fixed ones, and plots them") {
  ScratchDir dir;
  std::string rows = grid_rows("m.map", 4, 1, 0, 3, {"1"}, {"1"});
  // After each instance's fixed-speed run, the same plan run by the executor.
  std::string with_execute;
  std::size_t begin = 0;
  while (begin < rows.size()) {
    const std::size_t end = rows.find('\n', begin) + 1;
    const std::string line = rows.substr(begin, end - begin);
    with_execute += line;
    if (line.find(",fixed,") != std::string::npos) {
      std::string executed = line;
      executed.replace(executed.find(",fixed,"), 7, ",execute,");
      with_execute += executed;
    }
    begin = end;
  }
  mapfkc::test::write_file(dir / "a.csv", kHeader + with_execute);
  const auto r = run_mapfkc("bench --merge a.csv --csv all.csv --plot all.png", dir.path());
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("12 runs: 12 solved") != std::string::npos);
  CHECK(slurp(dir / "all.csv") == kHeader + with_execute);
  CHECK(std::filesystem::file_size(dir / "all.png") > 1000);
  // An executed speed the other shard's instances do not run is a mix.
  mapfkc::test::write_file(dir / "b.csv", kHeader + "m.map,4,3,4,execute,,,2,1,0.5,12,6,90,1,0\n");
  const auto mixed = run_mapfkc("bench --merge a.csv b.csv --csv mixed.csv", dir.path());
  check_refused(mixed,
                "executed speed 2 in b.csv; the instances of a.csv run speed steps 1 x "
                "heuristics h1,h2 and fixed speeds 1, executed 1");
}
