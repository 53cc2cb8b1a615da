#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <functional>
#include <string>

namespace fdit {

// Runs `work` in a forked child and returns the string it produced. OMPL seeds every random
// generator from one process-wide sequence; children forked before any generator exists start
// from the same state, so two planner runs in two children see the same random numbers.
inline std::string runInChild(const std::function<std::string()>& work) {
  int fds[2];
  if (pipe(fds) != 0) return "pipe failed";
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const std::string out = work();
    std::size_t written = 0;
    while (written < out.size()) {
      const ssize_t w = write(fds[1], out.data() + written, out.size() - written);
      if (w <= 0) break;
      written += static_cast<std::size_t>(w);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string result;
  char buf[65536];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) result.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) result += "\n<child failed>";
  return result;
}

}  // namespace fdit
