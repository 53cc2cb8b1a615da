# A scene file composes the geometry engines below it (box worlds, robots), so it sits above
# them: reading one checks its start and goal with the checker it describes.
fdit_add_library(scene FOLDER fdit/scene
  SOURCES generators.cpp scene_yaml_parts.cpp robot_section.cpp scene_checkers.cpp scene_file.cpp
  PUBLIC fdit::common fdit::validity fdit::robot)
