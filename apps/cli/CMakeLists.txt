# CLI glue every command shares: the checks every number option goes through (a file of its
# own: CLI11 costs seconds a translation unit).
fdit_add_library(cli FOLDER fdit/cli SOURCES number_checks.cpp
  PUBLIC fdit::common CLI11::CLI11)
