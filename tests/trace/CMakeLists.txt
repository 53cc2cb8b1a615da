# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_trace
  SOURCES test_round_trip.cpp test_truncation.cpp test_corrupt.cpp test_index.cpp test_index_file.cpp
          test_index_temp_files.cpp test_replay.cpp test_sample_slots.cpp
          test_writer_files.cpp test_csv_export.cpp test_values.cpp test_run_frame.cpp
          test_binary_layout.cpp
  LIBS fdit::trace fdit::common fdit_test_support nlohmann_json::nlohmann_json
       zstd::libzstd_shared)
