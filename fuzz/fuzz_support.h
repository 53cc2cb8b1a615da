#pragma once

// What every fuzz target shares: a scratch folder of its own (inputs that the code reads from
// a file are written there), and the rule for what counts as a finding. A user's mistake must
// end as InputError or UsageError (one line, exit code 2); any other exception that escapes is
// a defect ("fdit: internal error", exit code 1), as is any crash, leak, hang or undefined
// behaviour the sanitizers see.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "fdit/common/input_error.h"
#include "fdit/common/usage_error.h"

namespace fdit::fuzz {

// /tmp/fdit-fuzz-<pid>/, created on first use, with `scenes` a copy of the repository's
// scenes/ (recipes and campaigns name scenes as ../scenes/...).
const std::string& scratchFolder();

// Writes `size` bytes to `name` in the scratch folder and returns its path.
std::string writeInput(const std::string& name, const std::uint8_t* data, std::size_t size);

// Prints what escaped and aborts, so libFuzzer keeps the input as a crash.
[[noreturn]] void reportEscaped(const char* what);

// Runs `body`, which may refuse its input only as a user's mistake.
template <class F>
void expectCleanRefusal(F body) {
  try {
    body();
  } catch (const InputError&) {
  } catch (const UsageError&) {
  } catch (const std::exception& e) {
    reportEscaped(e.what());
  }
}

}  // namespace fdit::fuzz
