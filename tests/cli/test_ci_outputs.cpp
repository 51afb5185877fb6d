// `validate` for CI: the summary at the end of the
// text and alone with --summary, --fail-on, JUnit XML checked against
// tests/data/cli/junit.xsd with xmllint, and the README's CI script run as
// a CI job would run it.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "run_command.hpp"
#include "test_support.hpp"

using namespace mapfkc::test;
namespace fs = std::filesystem;

namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

const std::string kFeasible = quoted(mapfkc::test::data("validator/spec_example.json"));
const std::string kGolden = quoted(mapfkc::test::data("validator/golden_plan.json"));
// head_on_plan: one collision (contact) and two speed violations (limit).
const std::string kHeadOn = quoted(mapfkc::test::data("review/head_on_plan.json"));

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// xmllint --schema junit.xsd FILE: 0 when FILE is valid.
int schema_check(const fs::path& xml, const fs::path& dir) {
  REQUIRE_MESSAGE(std::string(MAPFKC_XMLLINT) != "",
                  "xmllint not found: install libxml2-utils (make deps)");
  return shell("cd " + quoted(dir) + " && " + std::string(MAPFKC_XMLLINT) + " --noout --schema " +
               quoted(mapfkc::test::data("cli/junit.xsd")) + " " + quoted(xml) +
               " >xmllint.txt 2>&1");
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("validate: the text ends with counts per type and class and the worst agents") {
  ScratchDir dir;
  const auto r = run_mapfkc("validate " + kHeadOn, dir.path());
  CHECK(r.exit_code == 1);
  INFO(r.out);
  const std::string tail =
      "by type: collision 1, speed 2\n"
      "by class: contact 1, limit 2, consistency 0, task 0\n";
  CHECK(r.out.find(tail) != std::string::npos);
  CHECK(r.out.find("\nmost violations: agent ") != std::string::npos);
  CHECK(r.out.ends_with(" violations\n"));
  CHECK(r.out.rfind("infeasible: ") > r.out.find("most violations"));
  const auto summary = run_mapfkc("validate " + kHeadOn + " --summary", dir.path());
  CHECK(summary.exit_code == 1);
  CHECK(summary.out.find("t=") == std::string::npos);  // no violation lines
  CHECK(summary.out.starts_with(tail));
  CHECK(std::count(summary.out.begin(), summary.out.end(), '\n') == 4);
  const auto feasible = run_mapfkc("validate " + kFeasible + " --summary", dir.path());
  CHECK(feasible.out == "feasible: 1 agent, 4 states, 0 violations\n");
}

TEST_CASE("validate --fail-on: exit 1 only for violations of the classes named") {
  ScratchDir dir;
  CHECK(run_mapfkc("validate " + kHeadOn + " --fail-on contact", dir.path()).exit_code == 1);
  CHECK(run_mapfkc("validate " + kHeadOn + " --fail-on limit", dir.path()).exit_code == 1);
  const auto consistency = run_mapfkc("validate " + kHeadOn + " --fail-on consistency", dir.path());
  CHECK(consistency.exit_code == 0);
  CHECK(consistency.out.find("infeasible: ") != std::string::npos);  // the verdict stays true
  CHECK(run_mapfkc("validate " + kHeadOn + " --fail-on consistency,limit", dir.path()).exit_code ==
        1);
  CHECK(run_mapfkc("validate " + kFeasible + " " + kHeadOn + " --fail-on consistency", dir.path())
            .exit_code == 0);
  CHECK(run_mapfkc("validate " + kFeasible + " " + kHeadOn + " --fail-on contact", dir.path())
            .exit_code == 1);
  const auto bad = run_mapfkc("validate " + kHeadOn + " --fail-on contacts", dir.path());
  check_refused(bad, "contacts");
}

TEST_CASE(
    "validate --junit: one testcase per plan, a failure per class, valid against the schema") {
  ScratchDir dir;
  mapfkc::test::write_file(dir / "broken & <odd>.json", "{\"format\": \"mapfkc.plan\"");
  const auto r = run_mapfkc("validate " + kFeasible + " " + kHeadOn + " " + kGolden +
                                " 'broken & <odd>.json' --junit results.xml",
                            dir.path());
  CHECK(r.exit_code == 2);
  const std::string xml = slurp(dir / "results.xml");
  INFO(xml);
  CHECK(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites "));
  CHECK(occurrences(xml, "<testcase ") == 4);
  CHECK(xml.find("tests=\"4\" failures=\"2\" errors=\"1\"") != std::string::npos);
  CHECK(xml.find("<failure type=\"contact\" message=\"1 contact violation: collision 1\">") !=
        std::string::npos);
  CHECK(xml.find("<failure type=\"limit\" message=\"2 limit violations: speed 2\">") !=
        std::string::npos);
  // The golden plan has violations of all three classes, the feasible one none.
  CHECK(occurrences(xml, "<failure ") == 2 + 3);
  CHECK(xml.find("name=\"broken &amp; &lt;odd&gt;.json\"") != std::string::npos);
  CHECK(occurrences(xml, "<error type=\"input\"") == 1);
  CHECK(schema_check(dir / "results.xml", dir.path()) == 0);
  INFO(slurp(dir / "xmllint.txt"));

  // With --fail-on, the other classes are not failures; and the bytes are stable.
  const auto contact =
      run_mapfkc("validate " + kHeadOn + " --junit contact.xml --fail-on contact", dir.path());
  CHECK(contact.exit_code == 1);
  const std::string only = slurp(dir / "contact.xml");
  CHECK(occurrences(only, "<failure ") == 1);
  CHECK(only.find("not failing (--fail-on): 2 limit violations: speed 2") != std::string::npos);
  CHECK(schema_check(dir / "contact.xml", dir.path()) == 0);
  run_mapfkc("validate " + kHeadOn + " --junit again.xml --fail-on contact", dir.path());
  CHECK(slurp(dir / "again.xml") == only);
}

TEST_CASE("validate --junit: a file name with invalid UTF-8 or control bytes gives valid XML") {
  ScratchDir dir;
  const std::string name = "bad\xff\xfe\x1b[31m.json";
  std::string plan = slurp(mapfkc::test::data("validator/spec_example.json"));
  plan.replace(plan.find("../../../samples/maps/map1.map"), 30,
               (fs::path(MAPFKC_SAMPLES) / "maps" / "map1.map").string());
  mapfkc::test::write_file(dir / name, plan);
  const auto r = run_mapfkc("validate \"$(printf 'bad\\377\\376\\033[31m.json')\" --junit out.xml",
                            dir.path());
  INFO(r.err);
  CHECK(r.exit_code == 0);
  const std::string xml = slurp(dir / "out.xml");
  CHECK(xml.find("name=\"bad\\xff\\xfe\\x1b[31m.json\"") != std::string::npos);
  CHECK(xml.find('\x1b') == std::string::npos);
  CHECK(xml.find('\xff') == std::string::npos);
  CHECK(schema_check(dir / "out.xml", dir.path()) == 0);
}

TEST_CASE("validate --junit: one unreadable plan gives the XML too, exit 2") {
  ScratchDir dir;
  mapfkc::test::write_file(dir / "bad.json", "{\"format\": \"mapfkc.plan\"");
  const auto r = run_mapfkc("validate bad.json --junit j.xml --report r.json", dir.path());
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("mapfkc: error: bad.json: ") == 0);
  CHECK_FALSE(fs::exists(dir / "r.json"));
  const std::string xml = slurp(dir / "j.xml");
  INFO(xml);
  CHECK(xml.find("tests=\"1\" failures=\"0\" errors=\"1\"") != std::string::npos);
  CHECK(xml.find("<testcase name=\"bad.json\" classname=\"mapfkc.validate\">\n      <error "
                 "type=\"input\" message=\"bad.json: ") != std::string::npos);
  CHECK(schema_check(dir / "j.xml", dir.path()) == 0);
}

TEST_CASE("validate --junit: failure texts hold real line breaks, not an escaped n") {
  ScratchDir dir;
  REQUIRE(run_mapfkc("validate " + kHeadOn + " --junit j.xml", dir.path()).exit_code == 1);
  const std::string xml = slurp(dir / "j.xml");
  INFO(xml);
  CHECK(xml.find("\\n") == std::string::npos);
  const std::size_t body = xml.find("<failure type=\"limit\"");
  REQUIRE(body != std::string::npos);
  const std::string failure = xml.substr(body, xml.find("</failure>", body) - body);
  CHECK(occurrences(failure, "\n") == 2);  // the two speed violations, one line each
  CHECK(xml.find("<system-out>infeasible: 3 agents") != std::string::npos);
  CHECK(schema_check(dir / "j.xml", dir.path()) == 0);
}

TEST_CASE("validate: a file name cannot forge another verdict line") {
  ScratchDir dir;
  fs::copy_file(mapfkc::test::data("review/head_on_plan.json"), dir / "h.json");
  fs::copy_file(mapfkc::test::data("review/open.map"), dir / "open.map");
  const std::string evil = "x\nevil.json: feasible: 1 agent, 1 state, 0 violations\x1b[8m";
  fs::copy_file(dir / "h.json", dir / evil);
  const auto r = run_mapfkc(
      "validate h.json \"$(printf 'x\\nevil.json: feasible: 1 agent, 1 state, 0 "
      "violations\\033[8m')\"",
      dir.path());
  INFO(r.out);
  INFO(r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("\nevil.json") == std::string::npos);
  CHECK(r.out.find('\x1b') == std::string::npos);
  CHECK(
      r.out.find("x\\nevil.json: feasible: 1 agent, 1 state, 0 violations\\x1b[8m: infeasible: ") !=
      std::string::npos);
  CHECK(occurrences(r.out, "\n") == 3);  // two verdicts and the summary
}

TEST_CASE("validate --fail-on: each verdict line says whether it fails the gate") {
  ScratchDir dir;
  const auto r =
      run_mapfkc("validate " + kFeasible + " " + kHeadOn + " " + kGolden + " --fail-on consistency",
                 dir.path());
  INFO(r.out);
  CHECK(r.exit_code == 1);  // the golden plan has consistency violations, head_on none
  CHECK(r.out.find(
            "spec_example.json: feasible: 1 agent, 4 states, 0 violations; passes the gate\n") !=
        std::string::npos);
  CHECK(r.out.find("head_on_plan.json: infeasible: 3 agents, 13 states, 3 violations; passes the "
                   "gate\n") != std::string::npos);
  CHECK(r.out.find("golden_plan.json: infeasible: 9 agents, 25 states, 13 violations; fails the "
                   "gate\n") != std::string::npos);
  CHECK(r.out.ends_with("3 plans; 1 fails the gate (--fail-on consistency): " +
                        (fs::path(MAPFKC_TEST_DATA) / "validator" / "golden_plan.json").string() +
                        "\n"));
  const auto limits =
      run_mapfkc("validate " + kHeadOn + " --fail-on contact,consistency", dir.path());
  CHECK(limits.exit_code == 1);  // the collision
  const auto only_limits = run_mapfkc("validate " + kHeadOn + " --fail-on consistency", dir.path());
  CHECK(only_limits.exit_code == 0);
  CHECK(only_limits.out.ends_with(
      "infeasible: 3 agents, 13 states, 3 violations\npasses the gate (--fail-on consistency)\n"));
  const auto every = run_mapfkc("validate " + kFeasible + " " + kHeadOn, dir.path());
  CHECK(every.out.ends_with("2 plans; 1 fails the gate (every class): " +
                            (fs::path(MAPFKC_TEST_DATA) / "review" / "head_on_plan.json").string() +
                            "\n"));
}

TEST_CASE("validate --import KIND with several files judges each") {
  ScratchDir dir;
  const auto import_data = [](const char* name) {
    return quoted(fs::path(MAPFKC_TEST_DATA) / "import" / name);
  };
  const std::string map = " --map " + import_data("lorr.map");
  mapfkc::test::write_file(dir / "broken.json", "{\"actionModel\": ");
  const auto r =
      run_mapfkc("validate --import lorr " + import_data("lorr_2023.json") + " " +
                     import_data("lorr_collide.json") + " broken.json" + map + " --junit j.xml",
                 dir.path());
  INFO(r.out);
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.find("lorr_2023.json: feasible: ") != std::string::npos);
  CHECK(r.out.find("lorr_collide.json: infeasible: ") != std::string::npos);
  CHECK(r.err.find("mapfkc: error: broken.json: ") == 0);
  const std::string xml = slurp(dir / "j.xml");
  CHECK(occurrences(xml, "<testcase ") == 3);
  CHECK(xml.find("tests=\"3\" failures=\"1\" errors=\"1\"") != std::string::npos);
  CHECK(schema_check(dir / "j.xml", dir.path()) == 0);
  // auto: each file recognised on its own.
  const auto mixed = run_mapfkc("validate --import auto " + import_data("lorr_2026.json") + " " +
                                    import_data("lacam_oriented.txt") + map,
                                dir.path());
  INFO(mixed.err);
  CHECK(occurrences(mixed.err, "--import auto: reading ") == 2);
  CHECK(mixed.err.find("as lorr") != std::string::npos);
  CHECK(mixed.err.find("as lacam") != std::string::npos);
  CHECK(occurrences(mixed.out, "\n") == 3);
}

TEST_CASE("validate --junit: the schema check itself refuses what CI servers would not read") {
  ScratchDir dir;
  mapfkc::test::write_file(
      dir / "wrong.xml", "<testsuites><testsuite name=\"s\"><testcase/></testsuite></testsuites>");
  CHECK(schema_check(dir / "wrong.xml", dir.path()) != 0);  // tests= and name= missing
}

TEST_CASE("README: the CI snippets' script is included verbatim and runs as a CI job") {
  const fs::path source = fs::path(MAPFKC_TEST_DATA).parent_path().parent_path();
  const std::string script = slurp(source / "ci" / "validate_plans.sh");
  const std::string readme = slurp(source / "README.md");
  REQUIRE(!script.empty());
  CHECK(readme.find(script) != std::string::npos);
  ScratchDir dir;
  fs::create_directories(dir / "plans");
  const auto run_script = [&](const std::string& env, const std::string& plans) {
    return shell("cd " + quoted(dir.path()) + " && env MAPFKC='" MAPFKC_BINARY "' " + env +
                 " bash " + quoted(source / "ci" / "validate_plans.sh") + " " + plans +
                 " >out.txt 2>&1");
  };
  CHECK(run_script("", kFeasible) == 0);
  CHECK(fs::exists(dir / "mapfkc-junit.xml"));
  CHECK(run_script("", kFeasible + " " + kHeadOn) == 1);
  CHECK(run_script("FAIL_ON=consistency JUNIT=j.xml", kHeadOn) == 0);
  CHECK(schema_check(dir / "j.xml", dir.path()) == 0);
  fs::copy_file(mapfkc::test::data("review/head_on_plan.json"), dir / "plans" / "a.json");
  fs::copy_file(mapfkc::test::data("review/open.map"), dir / "plans" / "open.map");
  CHECK(run_script("FAIL_ON=contact", "") == 1);  // the default: plans/*.json
}
