# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_scene
  SOURCES test_scene_file.cpp test_scene_yaml.cpp test_generators.cpp test_robot_scene_file.cpp
  LIBS fdit::scene fdit::common)
