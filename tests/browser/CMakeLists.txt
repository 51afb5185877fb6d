# The review page in a real browser (Debian's chromium, headless, through
# puppeteer-core from npm). Skipped, with the reason, where chromium, node or
# tests/browser/node_modules are missing; `make deps` provides all three.
add_test(NAME browser.review_page
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_review_page_test.sh $<TARGET_FILE:mapfkc>
          ${CMAKE_CURRENT_BINARY_DIR}/review_page)
set_tests_properties(browser.review_page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
  LABELS browser)

# The replay on a 1000-agent Map3 plan: the page's positions against the
# validator's (replay_positions, a test-only tool), seek, follow, hover, load
# time and frame rate, and the summary at two widths.
add_executable(replay_positions replay_positions.cpp)
target_link_libraries(replay_positions PRIVATE mapfkc::validator mapfkc::format)
mapfkc_warnings(replay_positions)
add_test(NAME browser.replay
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_replay_test.sh $<TARGET_FILE:mapfkc>
          $<TARGET_FILE:replay_positions> ${CMAKE_CURRENT_BINARY_DIR}/replay)
# Planning the 1000 agents takes about 30 s in a release build (the plan is
# kept for the next run); a sanitizer build plans several times slower.
if(MAPFKC_SANITIZE)
  set(replay_timeout 1800)
else()
  set(replay_timeout 600)
endif()
set_tests_properties(browser.replay PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${replay_timeout}
  LABELS browser)
