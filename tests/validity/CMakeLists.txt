# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_validity SOURCES test_validity.cpp LIBS fdit::validity fdit::common)
