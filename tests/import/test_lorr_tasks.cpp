// The tasks of a LoRR output (Plan::run) and the validator's task class:
// each check is shown to fire on the hand-made 2024 fixture edited to break
// it, and to stay quiet on PlanViz's own example outputs.
#include <doctest/doctest.h>

#include <string>

#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/lorr_import.hpp"
#include "mapfkc/validator/validator.hpp"

using namespace mapfkc;
using namespace mapfkc::import;

namespace {

const std::string kData = std::string(MAPFKC_TEST_DATA) + "/import/";

std::string fixture() { return read_text_file(kData + "lorr_2024.json"); }

/// `text` with its one occurrence of `from` replaced by `to`.
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  return text.replace(at, from.size(), to);
}

Plan parse(const std::string& text) {
  return parse_lorr_output(text, "out.json", map_ref_from_file(kData + "lorr.map"), 1.0,
                           LorrPaths::actual);
}

/// The task violations' types, by name, with their counts.
std::map<std::string, std::size_t> task_violations(const Plan& plan) {
  std::map<std::string, std::size_t> out;
  for (const auto& [type, n] : validator::validate(plan).counts_by_type())
    if (class_of(type) == ViolationClass::task) out[std::string(name_of(type))] = n;
  return out;
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

using Counts = std::map<std::string, std::size_t>;

}  // namespace

TEST_CASE("lorr tasks: the 2024 fixture's tasks, holdings and events, judged consistent") {
  const Plan plan = parse(fixture());
  REQUIRE(plan.run.has_value());
  const RunTasks& run = *plan.run;
  REQUIRE(run.tasks.size() == 2);
  CHECK(run.tasks[0].errands.size() == 1);
  CHECK(run.tasks[0].errands[0].cell == Cell{2, 3});  // [row 3, column 2]
  CHECK(run.tasks[0].errands[0].reached_tick == 3);
  CHECK(run.tasks[0].finish_tick == 3);
  REQUIRE(run.tasks[0].holdings.size() == 1);
  CHECK(run.tasks[0].holdings[0].agent == 1);
  CHECK_FALSE(run.tasks[1].finish_tick.has_value());
  CHECK(run.reported_finished == 1);
  CHECK(run.events.size() == 1);
  CHECK(task_violations(plan).empty());
  // The events are the executed run's: the planner's paths come without them.
  CHECK_FALSE(parse_lorr_output(fixture(), "out.json", map_ref_from_file(kData + "lorr.map"), 1.0,
                                LorrPaths::planner)
                  .run.has_value());
}

TEST_CASE("lorr tasks: each check fires when the file is edited to break it") {
  const std::string base = fixture();
  // The errand a cell further east: agent 1 is one cell short of it at tick 3.
  CHECK(task_violations(parse(edited(base, "[0, 0, [3, 2]]", "[0, 0, [3, 3]]"))) ==
        Counts{{"task_errand", 1}});
  // The event a tick early: short of it then, and holding it after finishing.
  CHECK(task_violations(parse(edited(base, "[[3, 1, 0, 1]]", "[[2, 1, 0, 1]]"))) ==
        Counts{{"task_errand", 1}, {"task_schedule", 1}});
  // Its schedule gives agent 1 the other task (the fixture's old mistake).
  CHECK(task_violations(parse(edited(base, "\"actualSchedule\": [\"0:1\", \"0:0\"]",
                                     "\"actualSchedule\": [\"0:0\", \"0:1\"]"))) ==
        Counts{{"task_schedule", 1}});
  // Held on after it is finished.
  const std::string longer = edited(edited(base, "\"makespan\": 3", "\"makespan\": 5"),
                                    "\"actualPaths\": [\"F,R,W\", \"F,C,F\"]",
                                    "\"actualPaths\": [\"F,R,W\", \"F,C,F,W,W\"]");
  CHECK(task_violations(parse(longer)) == Counts{{"task_schedule", 1}});
  CHECK(task_violations(parse(edited(longer, "\"actualSchedule\": [\"0:1\", \"0:0\"]",
                                     "\"actualSchedule\": [\"0:1\", \"0:0,4:-1\"]")))
            .empty());
  CHECK(task_violations(parse(edited(base, "\"numTaskFinished\": 1", "\"numTaskFinished\": 2"))) ==
        Counts{{"task_count", 1}});
  // Task 1's errand moved onto the obstacle at row 1, column 1.
  CHECK(task_violations(parse(edited(base, "[1, 0, [2, 1]]", "[1, 0, [1, 1]]"))) ==
        Counts{{"task_obstacle", 1}});
  // Two errands of task 0: (3,1) at tick 1, (3,2) at tick 3; listed in turn,
  // then out of time order.
  const std::string two = edited(edited(base, "[0, 0, [3, 2]]", "[0, 0, [3, 1, 3, 2]]"),
                                 "[[3, 1, 0, 1]]", "[[1, 1, 0, 1], [3, 1, 0, 2]]");
  CHECK(task_violations(parse(two)).empty());
  CHECK(task_violations(
            parse(edited(two, "[[1, 1, 0, 1], [3, 1, 0, 2]]", "[[3, 1, 0, 2], [1, 1, 0, 1]]"))) ==
        Counts{{"task_order", 2}});  // the tick goes back; errand 2 before errand 1
}

TEST_CASE("lorr tasks: task violations go through the report's JSON and back") {
  const std::string broken =
      edited(edited(fixture(), "\"numTaskFinished\": 1", "\"numTaskFinished\": 2"),
             "[0, 0, [3, 2]]", "[0, 0, [3, 3]]");
  const Report report = validator::validate(parse(broken));
  REQUIRE(report.violations.size() == 2);
  const std::string text = format_report(report);
  CHECK(text.find("\"type\": \"task_count\", \"agents\": []") != std::string::npos);
  CHECK(text.find("\"task\": 0") != std::string::npos);
  const Report back = parse_report(text, "report.json");
  CHECK(format_report(back) == text);
  CHECK(back.counts_by_class()[static_cast<std::size_t>(ViolationClass::task)] == 2);
  // Only a task violation may name no agent.
  std::string bad = text;
  bad.replace(bad.find("task_count"), 10, "collision");
  std::string error;
  try {
    parse_report(bad, "report.json");
  } catch (const InputError& e) {
    error = e.what();
  }
  CHECK(error.find("/violations/0/agents: expected an array of at least 1") != std::string::npos);
}

TEST_CASE("lorr tasks: what cannot be read as a run is refused with its JSON path") {
  const std::string base = fixture();
  CHECK(error_of(edited(base, "[[3, 1, 0, 1]]", "[[3, 5, 0, 1]]"))
            .find("/events/0/1: names agent 5, teamSize says 2 agents") != std::string::npos);
  CHECK(error_of(edited(base, "[[3, 1, 0, 1]]", "[[3, 1, 7, 1]]")).find("names task 7") !=
        std::string::npos);
  CHECK(error_of(edited(base, "[[3, 1, 0, 1]]", "[[3, 1, 0, 2]]"))
            .find("/events/0/3: names errand 2 of task 0, which has 1") != std::string::npos);
  CHECK(error_of(edited(base, "[1, 0, [2, 1]]", "[1, 0, [9, 1]]")).find("/tasks/1/2/0") !=
        std::string::npos);
  CHECK(error_of(edited(base, "[1, 0, [2, 1]]", "[1, 0, [9, 1]]")).find("off the 5x4 map") !=
        std::string::npos);
  CHECK(error_of(edited(base, "\"numTaskFinished\": 1", "\"numTaskFinished\": \"1\""))
            .find("/numTaskFinished: expected a count (an integer), found a string") !=
        std::string::npos);
  CHECK(error_of(edited(base, "\"actualSchedule\": [\"0:1\", \"0:0\"]",
                        "\"actualSchedule\": [\"0:1\", \"0:9\"]"))
            .find("/actualSchedule/1: character 1: names task 9") != std::string::npos);
  // Ticks and task ids are runs of decimal digits, too large past an int,
  // and past int64 as well (no wrap-around).
  for (const char* schedule :
       {"99999999999999999999:0", "0:-99999999999999999999", "2147483648:0"}) {
    CAPTURE(schedule);
    CHECK(error_of(edited(base, "\"actualSchedule\": [\"0:1\", \"0:0\"]",
                          std::string("\"actualSchedule\": [\"0:1\", \"") + schedule + "\"]"))
              .find("/actualSchedule/1: character ") != std::string::npos);
  }
  CHECK(error_of(edited(base, "\"actualSchedule\": [\"0:1\", \"0:0\"]",
                        "\"actualSchedule\": [\"0:1\", \"0:+0\"]"))
            .find("/actualSchedule/1: character 3: expected tick:task entries") !=
        std::string::npos);
  CHECK(
      error_of(edited(base, "[[0, 0, [3, 2]], [1, 0, [2, 1]]]", "[[0, 0, [3, 2]], [0, 0, [2, 1]]]"))
          .find("task 0 is listed twice") != std::string::npos);
}

TEST_CASE("lorr tasks: PlanViz's examples carry their tasks and agree with themselves") {
  struct Example {
    std::string file;
    std::size_t tasks;
    long long finished;
  };
  const MapRef warehouse = map_ref_from_file(kData + "planviz/warehouse_small.map");
  for (const Example& e : {Example{"warehouse_small_2023.json", 160, 100},
                           Example{"warehouse_small_2024.json", 73, 33},
                           Example{"warehouse_small_2026.json", 587, 387}}) {
    CAPTURE(e.file);
    const Plan plan =
        read_lorr_output(kData + "planviz/" + e.file, warehouse, 1.0, LorrPaths::actual);
    REQUIRE(plan.run.has_value());
    CHECK(plan.run->tasks.size() == e.tasks);
    CHECK(plan.run->reported_finished == e.finished);
    CHECK(task_violations(plan).empty());
  }
  // The 2023 layout with the MAPF action model: 409 tasks, 300 finished.
  const Plan mapf = read_lorr_output(kData + "planviz/mapf_plan_example.json",
                                     map_ref_from_file(kData + "planviz/random-32-32-20.map"), 1.0,
                                     LorrPaths::actual);
  REQUIRE(mapf.run.has_value());
  CHECK(mapf.run->tasks.size() == 409);
  CHECK(mapf.run->reported_finished == 300);
  CHECK(task_violations(mapf).empty());
}
