mapfkc_test(test_format
  SOURCES test_movingai.cpp test_instance.cpp test_plan.cpp test_report.cpp test_file_io.cpp
    test_classical_path.cpp test_lorr_import.cpp test_tracker_import.cpp
    test_lacam_orientations.cpp test_message_text.cpp test_json_stream.cpp test_plan_digest.cpp
  LIBS mapfkc::format)

# The importers of other planners' plans, each judged by the validator.
mapfkc_test(test_format_import
  SOURCES test_map_file.cpp test_libmrp_import.cpp test_ccbs_import.cpp test_aasipp_import.cpp
          test_paths_import.cpp test_section_path.cpp test_importer_entries.cpp
  LIBS mapfkc::format mapfkc::validator)
