# The inspector's options, registered with CLI11 for both `fdit inspect` and `fdit-inspect`
# (a file of its own: CLI11 costs seconds a translation unit).
fdit_add_library(cli FOLDER fdit/cli SOURCES inspect_cli.cpp
  PUBLIC fdit::viz_inspector
  PRIVATE fdit::viz_render fdit::viz_replay CLI11::CLI11)
