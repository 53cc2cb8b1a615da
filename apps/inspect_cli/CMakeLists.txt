# The inspector's options, registered with CLI11 for both `fdit inspect` (in fdit-draw) and the
# fdit-inspect window (namespace fdit::cli, as all the executables' glue).
fdit_add_library(inspect_cli FOLDER fdit/inspect_cli SOURCES inspect_cli.cpp
  PUBLIC fdit::cli fdit::viz_inspector fdit::common CLI11::CLI11
  PRIVATE fdit::viz_render fdit::viz_replay)
