# The review page in a real browser (Debian's chromium, headless, through
# puppeteer-core from npm). Skipped, with the reason, where chromium, node or
# tests/browser/node_modules are missing; `make deps` provides all three.
add_test(NAME browser.review_page
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_review_page_test.sh $<TARGET_FILE:mapfkc>
          ${CMAKE_CURRENT_BINARY_DIR}/review_page)
set_tests_properties(browser.review_page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
  LABELS browser)

# The replay on a large Map3 plan: the page's positions against the
# validator's (replay_positions, a test-only tool), seek, follow, hover, load
# time and frame rate, and the summary at two widths.
add_executable(replay_positions replay_positions.cpp)
target_link_libraries(replay_positions PRIVATE mapfkc::validator mapfkc::format)
mapfkc_warnings(replay_positions)
# 1000 agents in the Release build only: a Debug build's planner takes about
# six times as long to plan them at fixed speed, the sanitizers' several
# times (docs/performance.md has the figures), and CI (.ci/run) runs the
# whole suite in both. Those builds
# replay 250 agents: every check stays (positions against the validator,
# load time, frame rate, seek, follow, the summary), and 250 is above the
# 200 agents up to which `report` writes a video by default and gives more
# violations than the page lists, as the checks on those need.
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT MAPFKC_SANITIZE)
  set(replay_agents 1000)
else()
  set(replay_agents 250)
endif()
add_test(NAME browser.replay
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_replay_test.sh $<TARGET_FILE:mapfkc>
          $<TARGET_FILE:replay_positions> ${CMAKE_CURRENT_BINARY_DIR}/replay ${replay_agents})
if(MAPFKC_SANITIZE)
  set(replay_timeout 1800)
else()
  set(replay_timeout 600)
endif()
set_tests_properties(browser.replay PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${replay_timeout}
  LABELS browser)

# The tasks panel of a lifelong run (Plan::run built by hand, as an importer
# fills it): its rows seek the replay and follow the task's agent, its
# errands drawn; the source's errors ring their agents; above the rows the
# page lists, only those in view are drawn; search by agent and task id;
# the minimap moves the view.
add_executable(task_page task_page.cpp)
target_link_libraries(task_page PRIVATE mapfkc::review mapfkc::validator mapfkc::format)
mapfkc_warnings(task_page)
add_test(NAME browser.tasks
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_tasks_test.sh $<TARGET_FILE:task_page>
          ${CMAKE_CURRENT_BINARY_DIR}/tasks)
set_tests_properties(browser.tasks PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS browser)
