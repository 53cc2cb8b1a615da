#pragma once

#include <string>

namespace fdit {

// While a SignalNote exists, a signal that ends the process — a crash (SIGSEGV, SIGBUS, SIGFPE,
// SIGILL, SIGABRT) or an interruption (SIGINT, SIGTERM, SIGHUP) — first prints one line to
// stderr, "fdit: <signal name> (<description>); <note>", e.g. where the unfinished output is,
// and then ends the process as the signal would have (same exit status). SIGKILL cannot be
// caught; for that case the note has to be documented. One note at a time: a second replaces
// the first until it is destroyed.
class SignalNote {
 public:
  explicit SignalNote(const std::string& note);
  ~SignalNote();
  SignalNote(const SignalNote&) = delete;
  SignalNote& operator=(const SignalNote&) = delete;
};

}  // namespace fdit
