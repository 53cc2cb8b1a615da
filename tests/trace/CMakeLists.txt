# Test suites of this area (see fdit_add_test in ../CMakeLists.txt).
