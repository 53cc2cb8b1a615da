#pragma once

// CLI11 checks that read a number option's text strictly, once, at the edge, with the rules and
// messages of fdit/common/value_text.h: "--time: expected a number in (0, 1e+06], got 'nan'".
// Nothing wraps or rounds: "-1" is not a query number, "1e9" not a batch count, "nan" no time.
// Give every numeric option one (CLI11's own conversion accepts "nan" and wraps "-1").

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>

#include "fdit/common/value_text.h"

namespace fdit::cli {

// A whole number in [min, max], decimal digits only.
CLI::Validator wholeNumber(std::uint64_t min,
                           std::uint64_t max = std::numeric_limits<std::uint64_t>::max());

// A real number in `range` (never NaN; infinity only where the range allows it).
CLI::Validator realNumber(const RealRange& range);

// The longest time limit a run takes, in seconds: beyond it a deadline no longer fits the
// clock's range. --time, a scene's time_limit and a recipe's time are held to it.
constexpr double kMaxSeconds = 1e6;

}  // namespace fdit::cli
