// `mapfkc diff GOLDEN NEW`: the violations that appeared
// and disappeared, the change in counts, sum of costs and makespan, the
// gate on what appeared, and the JUnit XML of it.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "run_command.hpp"
#include "test_support.hpp"

using namespace mapfkc::test;
namespace fs = std::filesystem;

namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  REQUIRE(text.find(from) != std::string::npos);
  return text.replace(text.find(from), from.size(), to);
}

/// head_on_plan (a collision, two speed violations; v_max 1, radius 0.4)
/// as a.json, faster limits as fast.json, wider disks as wide.json.
void write_plans(const ScratchDir& dir) {
  const std::string plan = slurp(mapfkc::test::data("review/head_on_plan.json"));
  fs::copy_file(mapfkc::test::data("review/open.map"), dir / "open.map");
  mapfkc::test::write_file(dir / "a.json", plan);
  mapfkc::test::write_file(dir / "fast.json", replaced(plan, "\"v_max\": 1.0", "\"v_max\": 2.5"));
  mapfkc::test::write_file(dir / "wide.json", replaced(plan, "\"radius\": 0.4", "\"radius\": 0.6"));
}

}  // namespace

TEST_CASE("diff: the same verdict twice has nothing that appeared or disappeared") {
  ScratchDir dir;
  write_plans(dir);
  REQUIRE(run_mapfkc("validate a.json --report a.report.json", dir.path()).exit_code == 1);
  const auto r = run_mapfkc("diff a.report.json a.json", dir.path());
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out ==
        "by class: contact 1 -> 1, limit 2 -> 2, consistency 0 -> 0, task 0 -> 0\n"
        "sum of costs 35.000 -> 35.000 s (0.000); makespan 16.000 -> 16.000 s (0.000)\n"
        "0 appeared, 0 disappeared; passes the gate\n");
}

TEST_CASE("diff: what disappeared passes, what appeared fails the gate of its class") {
  ScratchDir dir;
  write_plans(dir);
  const auto fast = run_mapfkc("diff a.json fast.json", dir.path());
  INFO(fast.out);
  CHECK(fast.exit_code == 0);
  CHECK(fast.out.find("disappeared: t=") != std::string::npos);
  CHECK(fast.out.find(
            "by class: contact 1 -> 1, limit 2 -> 0 (-2), consistency 0 -> 0, task 0 -> 0\n") !=
        std::string::npos);
  CHECK(fast.out.ends_with("0 appeared, 2 disappeared; passes the gate\n"));
  // Back the other way, the speed violations appear: a limit failure.
  const auto slow = run_mapfkc("diff fast.json a.json", dir.path());
  CHECK(slow.exit_code == 1);
  CHECK(slow.out.find("appeared: t=") == 0);
  CHECK(slow.out.ends_with("2 appeared, 0 disappeared; fails the gate\n"));
  CHECK(run_mapfkc("diff fast.json a.json --fail-on contact", dir.path()).exit_code == 0);
  CHECK(run_mapfkc("diff fast.json a.json --fail-on limit", dir.path()).exit_code == 1);
  // Wider disks meet earlier: the collision is another one (its time moved).
  const auto wide = run_mapfkc("diff a.json wide.json --fail-on contact", dir.path());
  INFO(wide.out);
  CHECK(wide.exit_code == 1);
  CHECK(wide.out.find("appeared: t=") != std::string::npos);
  CHECK(wide.out.find(" collision ") != std::string::npos);
  // The model flags judge both plans alike: a speed limit for both.
  const auto flags = run_mapfkc("diff a.json fast.json --v-max 1", dir.path());
  CHECK(flags.exit_code == 0);
  CHECK(flags.out.ends_with("0 appeared, 0 disappeared; passes the gate\n"));
}

TEST_CASE("diff: --junit has one testcase whose failures are what appeared") {
  ScratchDir dir;
  write_plans(dir);
  CHECK(run_mapfkc("diff fast.json a.json --junit j.xml", dir.path()).exit_code == 1);
  const std::string xml = slurp(dir / "j.xml");
  INFO(xml);
  CHECK(xml.find("tests=\"1\" failures=\"1\" errors=\"0\"") != std::string::npos);
  CHECK(xml.find("<testcase name=\"a.json\"") != std::string::npos);
  CHECK(xml.find("<failure type=\"limit\" message=\"2 limit violations: speed 2\">") !=
        std::string::npos);
}

TEST_CASE("diff: a report without costs says so, bad input exits 2 writing nothing") {
  ScratchDir dir;
  write_plans(dir);
  const std::string old = "'" + mapfkc::test::data("render/small_report.json").string() + "'";
  const auto r = run_mapfkc("diff " + old + " " + old, dir.path());
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("sum of costs: not in GOLDEN (a report written before reports had it)") !=
        std::string::npos);
  mapfkc::test::write_file(dir / "broken.json", "{");
  check_refused(run_mapfkc("diff a.json broken.json --junit j.xml", dir.path()), "broken.json",
                {dir / "j.xml"});
  REQUIRE(run_mapfkc("validate a.json --report a.report.json", dir.path()).exit_code == 1);
  check_refused(run_mapfkc("diff a.report.json a.json --radius 1", dir.path()),
                "a.report.json: a report has the limits it was judged by");
}
