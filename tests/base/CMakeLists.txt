mapfkc_test(test_base
  SOURCES test_file_io.cpp test_message_text.cpp
  LIBS mapfkc::base)
