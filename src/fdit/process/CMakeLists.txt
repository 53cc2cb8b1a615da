# Child processes: this program's own path, running commands (posix_spawn, no shell) with
# captured output and a time-out, a pool of them, and shell quoting for showing command lines.
fdit_add_library(process FOLDER fdit/process
  SOURCES child_process.cpp self_executable.cpp shell_quote.cpp)
