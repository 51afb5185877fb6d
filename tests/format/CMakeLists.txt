mapfkc_test(test_format
  SOURCES test_movingai.cpp test_instance.cpp test_plan.cpp test_report.cpp
    test_reader_messages.cpp test_number_text.cpp test_csv_text.cpp test_json_stream.cpp
    test_plan_digest.cpp test_json_text.cpp test_text_lines.cpp test_motion.cpp test_disk_fit.cpp
  LIBS mapfkc::format)
