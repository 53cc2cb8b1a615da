# CLI glue both executables share: the inspector's options, registered with CLI11 for both
# `fdit inspect` and `fdit-inspect`, and the checks every number option goes through (files of
# their own: CLI11 costs seconds a translation unit).
fdit_add_library(cli FOLDER fdit/cli SOURCES inspect_cli.cpp number_checks.cpp
  PUBLIC fdit::viz_inspector fdit::common CLI11::CLI11
  PRIVATE fdit::viz_render fdit::viz_replay)
