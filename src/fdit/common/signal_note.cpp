#include "fdit/common/signal_note.h"

#include <signal.h>
#include <unistd.h>

#include <cstring>

namespace fdit {
namespace {

struct Named {
  int signal;
  const char* name;
  const char* what;
};

constexpr Named kSignals[] = {
    {SIGSEGV, "SIGSEGV", "a crash: invalid memory access"},
    {SIGBUS, "SIGBUS", "a crash: bus error"},
    {SIGFPE, "SIGFPE", "a crash: arithmetic error"},
    {SIGILL, "SIGILL", "a crash: illegal instruction"},
    {SIGABRT, "SIGABRT", "aborted"},
    {SIGINT, "SIGINT", "interrupted"},
    {SIGTERM, "SIGTERM", "terminated"},
    {SIGHUP, "SIGHUP", "the terminal went away"},
};

char g_note[4096];
bool g_active = false;
struct sigaction g_previous[sizeof kSignals / sizeof kSignals[0]];

void say(const char* s) {
  std::size_t n = std::strlen(s);
  while (n > 0) {
    const ssize_t w = ::write(STDERR_FILENO, s, n);
    if (w <= 0) return;
    s += w;
    n -= static_cast<std::size_t>(w);
  }
}

// Only async-signal-safe calls: write(2) and raise(3).
void onSignal(int sig) {
  for (const Named& s : kSignals) {
    if (s.signal != sig) continue;
    say("fdit: ");
    say(s.name);
    say(" (");
    say(s.what);
    say("); ");
    say(g_note);
    say("\n");
  }
  // SA_RESETHAND restored the default action, SA_NODEFER lets it act now.
  ::raise(sig);
}

}  // namespace

SignalNote::SignalNote(const std::string& note) {
  std::strncpy(g_note, note.c_str(), sizeof g_note - 1);
  g_note[sizeof g_note - 1] = '\0';
  if (g_active) return;
  g_active = true;
  struct sigaction a;
  std::memset(&a, 0, sizeof a);
  a.sa_handler = onSignal;
  a.sa_flags = SA_RESETHAND | SA_NODEFER;
  sigemptyset(&a.sa_mask);
  for (std::size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i) {
    sigaction(kSignals[i].signal, &a, &g_previous[i]);
  }
}

SignalNote::~SignalNote() {
  if (!g_active) return;
  for (std::size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i) {
    sigaction(kSignals[i].signal, &g_previous[i], nullptr);
  }
  g_active = false;
}

}  // namespace fdit
