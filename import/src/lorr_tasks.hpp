// The tasks of a League of Robot Runners output (its `tasks`, `events`,
// `actualSchedule`, `numTaskFinished`, `errors`, `scheduleErrors`) read as
// RunTasks for the validator and the page (docs/formats.md, "League of Robot
// Runners"). Only what the file says is read here; whether it agrees with
// itself and with the motion is the validator's (violation class "task").
#pragma once

#include <cstddef>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/json_cursor.hpp"
#include "mapfkc/format/run_tasks.hpp"

namespace mapfkc::import::lorr {

enum class TaskLayout {
  y2023,  // tasks [id, row, col]; events per agent [task, tick, "assigned"|"finished"]
  y2024,  // tasks [id, release, [row, col, …]]; events [tick, agent, task, errands done]
};

/// InputError (file and JSON path) where a value has the wrong type, an
/// event, schedule or error names an agent (id ≥ `agents`) or a task the
/// file does not list, an errand lies off `grid`, or a task id is given
/// twice. Fields the file does not have are left empty.
RunTasks read_run_tasks(const JsonCursor& root, TaskLayout layout, std::size_t agents,
                        const Grid& grid, double tick_s);

}  // namespace mapfkc::import::lorr
