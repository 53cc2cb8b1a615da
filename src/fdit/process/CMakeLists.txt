# Child processes: this program's own path, running commands (posix_spawn, no shell) with
# captured output and a time-out, a pool of them, and shell quoting for showing command lines.
# The web page starts no process: it has only the quoting (the inspector shows command lines).
if(FDIT_WEB)
  fdit_add_library(process FOLDER fdit/process SOURCES shell_quote.cpp)
else()
  fdit_add_library(process FOLDER fdit/process
    SOURCES child_process.cpp self_executable.cpp shell_quote.cpp)
endif()
