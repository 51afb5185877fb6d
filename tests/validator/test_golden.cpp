// The report of a hand-made plan with most violation types, compared byte
// for byte with tests/golden/validator/. UPDATE_GOLDEN=1 rewrites the file.
#include <doctest/doctest.h>

#include <string>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/validator/report_text.hpp"
#include "mapfkc/validator/validator.hpp"
#include "test_support.hpp"

using namespace mapfkc;

TEST_CASE("validator golden: the report of a plan with many violations") {
  const Plan plan = read_plan(std::string(MAPFKC_TEST_DATA) + "/validator/golden_plan.json");
  const Report report = validator::validate(plan);
  CHECK_FALSE(report.valid);
  const std::string json = format_report(report);
  mapfkc::test::check_golden_text("validator/golden_plan.report.json", json);
  const std::string text = validator::report_text(report);
  mapfkc::test::check_golden_text("validator/golden_plan.report.txt", text);
  // The report reads back to the same bytes.
  CHECK(format_report(parse_report(json, "golden")) == json);
}
