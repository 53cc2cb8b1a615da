# Test suites of this area (see fdit_add_test in ../CMakeLists.txt).
fdit_add_test(fdit_test_core
  SOURCES test_rng.cpp test_scene_file.cpp test_generators.cpp test_validity.cpp
    test_cost_curves.cpp
  LIBS fdit_all_core)
fdit_add_test(fdit_test_baselines SOURCES test_baselines.cpp LIBS fdit_all_core)
fdit_add_test(fdit_test_cli SOURCES test_cli.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(fdit_test_cli fdit)
