mapfkc_test(test_review
  SOURCES test_review_page.cpp
  LIBS mapfkc::review)
# The tests also check the page's internal pieces (escaping, the replay's data).
target_include_directories(test_review PRIVATE ${PROJECT_SOURCE_DIR}/review/src)
target_include_directories(test_review PRIVATE ${PROJECT_BINARY_DIR}/review/generated)
