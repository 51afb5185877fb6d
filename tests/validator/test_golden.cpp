// The report of a hand-made plan with most violation types, compared byte
// for byte with tests/golden/validator/. UPDATE_GOLDEN=1 rewrites the file.
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "mapfkc/format/file_io.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/validator/report_text.hpp"
#include "mapfkc/validator/validator.hpp"

using namespace mapfkc;

namespace {

void compare_with_golden(const std::string& name, const std::string& actual) {
  const std::string path = std::string(MAPFKC_GOLDEN) + "/validator/" + name;
  const char* update = std::getenv("UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    write_text_file_atomic(path, actual);
    MESSAGE("rewrote " << path);
    return;
  }
  std::ifstream in(path, std::ios::binary);
  REQUIRE_MESSAGE(in, "missing golden file " << path << " (run with UPDATE_GOLDEN=1)");
  std::stringstream expected;
  expected << in.rdbuf();
  CHECK(expected.str() == actual);
}

}  // namespace

TEST_CASE("validator golden: the report of a plan with many violations") {
  const Plan plan = read_plan(std::string(MAPFKC_TEST_DATA) + "/validator/golden_plan.json");
  const Report report = validator::validate(plan);
  CHECK_FALSE(report.valid);
  const std::string json = format_report(report);
  compare_with_golden("golden_plan.report.json", json);
  std::string text;
  for (const Violation& v : report.violations) text += validator::violation_line(v) + "\n";
  text += validator::verdict_line(report) + "\n";
  compare_with_golden("golden_plan.report.txt", text);
  // The report reads back to the same bytes.
  CHECK(format_report(parse_report(json, "golden")) == json);
}
