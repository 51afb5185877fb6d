#include <algorithm>

#include "mapfkc/format/report.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using mapfkc::test::expect_input_error;

namespace {

Report sample_report() {
  Report r;
  r.valid = false;
  r.limits = {0.5, 2.0, 1.0, std::nullopt, 1.0, 1e-6};
  r.overridden = {"d_max"};
  r.agents = 2;
  r.states = 9;
  Violation c;
  c.type = ViolationType::collision;
  c.agents = {0, 1};
  c.t = 2.1;
  c.t_end = 2.61;
  c.t_worst = 2.35;
  c.min_distance = 0.71;
  c.required = 1.0;
  c.at = Point{4.5, 2.0};
  Violation s;
  s.type = ViolationType::speed;
  s.agents = {1};
  s.state = 3;
  s.t = 1.0;
  s.value = 2.5;
  s.limit = 2.0;
  r.violations = {s, c};
  return r;
}

}  // namespace

TEST_CASE("a report round-trips to identical bytes") {
  const Report r = sample_report();
  const std::string text = format_report(r);
  CHECK(text.find(R"("d_max": null)") != std::string::npos);
  CHECK(text.find(R"("t_begin": 2.1, "t_end": 2.61)") != std::string::npos);
  const Report back = parse_report(text, "r.json");
  CHECK(back.violations.size() == 2);
  CHECK(back.violations[1].agents == std::vector<int>{0, 1});
  CHECK(back.violations[0].state == 3);
  CHECK(format_report(back) == text);
}

TEST_CASE("violations sort by time, then type, then agents") {
  std::vector<Violation> v(3);
  v[0].type = ViolationType::speed;
  v[0].t = 1.0;
  v[0].agents = {2};
  v[1].type = ViolationType::acceleration;
  v[1].t = 1.0;
  v[1].agents = {5};
  v[2].type = ViolationType::speed;
  v[2].t = 1.0;
  v[2].agents = {1};
  std::sort(v.begin(), v.end());
  CHECK(v[0].type == ViolationType::acceleration);
  CHECK(v[1].agents == std::vector<int>{1});
  CHECK(v[2].agents == std::vector<int>{2});
}

TEST_CASE("a report with an unknown violation type is refused") {
  std::string text = format_report(sample_report());
  text.replace(text.find("\"speed\""), 7, "\"spood\"");
  expect_input_error([&] { parse_report(text, "r.json"); },
                     "r.json: /violations/0/type: unknown violation type \"spood\"");
}

TEST_CASE("counts per class cover every violation found, listed or not") {
  Report report;
  Violation listed;
  listed.type = ViolationType::collision;
  listed.agents = {0, 1};
  report.violations = {listed};
  CHECK(report.counts_by_class() == ClassCounts{1, 0, 0});
  // A cut list: the counts say how many were found of each type.
  report.violation_counts = {{ViolationType::collision, 499500},
                             {ViolationType::speed, 3},
                             {ViolationType::acceleration, 4},
                             {ViolationType::goal, 2}};
  CHECK(report.counts_by_class() == ClassCounts{499500, 7, 2});
  CHECK(report.violation_total() == 499509);
}

namespace {

// sample_report()'s text with `from` replaced by `to` (which must be there).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = format_report(sample_report());
  const std::size_t at = text.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, from);
  return text.replace(at, from.size(), to);
}

void expect_refused(const std::string& from, const std::string& to, const std::string& message) {
  const std::string text = edited(from, to);
  expect_input_error([&] { parse_report(text, "r.json"); }, message);
}

}  // namespace

TEST_CASE("a report whose verdict contradicts its violations is refused") {
  expect_refused(R"("valid": false)", R"("valid": true)", "r.json: /valid: true with 2 violations");
  // No violations listed nor counted, yet infeasible.
  std::string text = format_report(sample_report());
  text.replace(text.find(R"("violations": 2})"), 16, R"("violations": 0})");
  text.replace(text.find("\"violations\": ["), std::string::npos, "\"violations\": []\n}\n");
  expect_input_error([&] { parse_report(text, "r.json"); },
                     "r.json: /valid: false with 0 violations");
}

TEST_CASE("a report whose counts disagree with its rows is refused") {
  expect_refused(R"("violations": 2})", R"("violations": 3})",
                 "r.json: /summary/violations: says 3 violations, the list has 2");
  expect_refused(
      R"("violations": 2})",
      R"("violations": 2, "violations_listed": 2, "violations_by_type": {"speed": 0, "collision": 0}})",
      "r.json: /summary/violations_by_type/collision: counts 0 collision violations, "
      "the list has 1");
  expect_refused(
      R"("violations": 2})",
      R"("violations": 9, "violations_listed": 2, "violations_by_type": {"speed": 1, "collision": 1}})",
      "r.json: /summary/violations: says 9 violations, violations_by_type counts 2");
  expect_refused(
      R"("violations": 2})",
      R"("violations": 5, "violations_listed": 3, "violations_by_type": {"speed": 4, "collision": 1}})",
      "r.json: /summary/violations_listed: says 3 violations are listed, the list has 2");
  // A cut list that agrees with itself reads.
  const std::string cut = edited(
      R"("violations": 2})",
      R"("violations": 5, "violations_listed": 2, "violations_by_type": {"speed": 4, "collision": 1}})");
  CHECK(parse_report(cut, "r.json").violation_total() == 5);
}

TEST_CASE("a report with impossible agents, limits or times is refused with its JSON path") {
  expect_refused(R"("agent": 1)", R"("agent": -3)",
                 "r.json: /violations/0/agent: agent ids are not negative (found -3)");
  expect_refused(R"("agents": [0, 1])", R"("agents": [0, -1])",
                 "r.json: /violations/1/agents/1: agent ids are not negative");
  expect_refused(R"("radius": 0.5)", R"("radius": -1)", "r.json: /limits/radius:");
  expect_refused(R"("tolerance": 1e-06)", R"("tolerance": -5)",
                 "r.json: /limits/tolerance: must not be negative (found -5)");
  expect_refused(R"("t": 1.0)", R"("t": 1e300)",
                 "r.json: /violations/0/t: beyond the plan bound of 1e9 (found 1e+300)");
  expect_refused(R"("t_end": 2.61)", R"("t_end": 1.0)",
                 "r.json: /violations/1/t_end: ends before t_begin");
  expect_refused(R"("at": [4.5, 2.0])", R"("at": [4.5, -2e12])",
                 "r.json: /violations/1/at/1: beyond the plan bound");
  expect_refused(R"("state": 3)", R"("state": -1)", "r.json: /violations/0/state:");
  expect_refused(R"("states": 9)", R"("states": -9)",
                 "r.json: /summary/states: must not be negative");
}

TEST_CASE("first_listed keeps the first violations of each type and every count") {
  mapfkc::Report report;
  report.valid = false;
  for (int i = 0; i < 5; ++i) {
    mapfkc::Violation v;
    v.type = i % 2 == 0 ? mapfkc::ViolationType::speed : mapfkc::ViolationType::collision;
    v.agents = {0, 1};
    v.t = i;
    report.violations.push_back(v);
  }
  const mapfkc::Report two = mapfkc::first_listed(report, 2);
  REQUIRE(two.violations.size() == 4);
  CHECK(two.violations[3].t == 3.0);  // speed 0, 2 and collision 1, 3
  CHECK(two.violation_total() == 5);
  CHECK(two.counts_by_type().at(mapfkc::ViolationType::speed) == 3);
  CHECK(mapfkc::first_listed(report, 0).violations.size() == 5);
}
