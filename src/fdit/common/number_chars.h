#pragma once

// Doubles to and from text through std::to_chars / std::from_chars: the shortest text that reads
// back as the same double, and a whole text read as one. GCC's library has both for doubles;
// the libc++ of the WebAssembly build (LLVM 14) has neither, so there the same contracts are
// kept with printf's %.*g (the fewest digits that read back) and strtod in the C locale. The
// digits are the same; where to_chars writes 1e+05, %g may write 100000.

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

namespace fdit {

#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
#define FDIT_HAVE_FLOAT_CHARCONV 1
#endif

// Writes `v` (finite) into [first, last) as the shortest text that reads back as `v`; returns
// the end of what was written, or nullptr when it does not fit.
inline char* shortestChars(char* first, char* last, double v) {
#ifdef FDIT_HAVE_FLOAT_CHARCONV
  const auto r = std::to_chars(first, last, v);
  return r.ec == std::errc() ? r.ptr : nullptr;
#else
  for (int digits = 1; digits <= 17; ++digits) {
    const int n = std::snprintf(first, static_cast<std::size_t>(last - first), "%.*g", digits, v);
    if (n < 0 || n >= last - first) return nullptr;
    if (digits == 17 || std::strtod(first, nullptr) == v) return first + n;
  }
  return nullptr;
#endif
}

// The whole of `text` as a double, or nullopt when it is not exactly one number (out of
// range included).
inline std::optional<double> parseDouble(std::string_view text) {
  double value = 0;
#ifdef FDIT_HAVE_FLOAT_CHARCONV
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
#else
  // from_chars takes no sign '+', no leading space and no hex; strtod would.
  if (text.empty() || text[0] == '+' || text[0] == ' ' ||
      text.find_first_of("xXpP\t\n ") != std::string_view::npos) {
    return std::nullopt;
  }
  const std::string copy(text);
  char* end = nullptr;
  value = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || value == HUGE_VAL || value == -HUGE_VAL) {
    return std::nullopt;
  }
#endif
  return value;
}

}  // namespace fdit
