#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace fdit {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command (no stdin), capturing its output and exit code; tests use it to drive the
// fdit executable the way a user does.
inline CommandResult runCommand(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen((command + " 2>&1 </dev/null").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Whether this build has the drawing commands (fdit-draw); -DFDIT_VIZ=OFF builds none, and the
// tests of commands that draw skip there.
constexpr bool kBuildDraws = FDIT_BUILD_DRAWS;

inline std::string fditCommand(const std::string& args) {
  return std::string("'") + FDIT_BINARY + "' " + args;
}

}  // namespace fdit
