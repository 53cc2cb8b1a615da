# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_common SOURCES test_input_file.cpp test_json_parse.cpp test_limits.cpp test_output_file.cpp test_populate_pages.cpp test_rng.cpp test_value_text.cpp
  LIBS fdit::common)
