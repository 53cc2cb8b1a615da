# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_process SOURCES test_child_process.cpp test_shell_quote.cpp
  LIBS fdit::process)
