#include "fdit/common/value_text.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <locale>
#include <sstream>

namespace fdit {

std::string numberText(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string pointText(const std::vector<double>& x) {
  std::string s = "(";
  for (std::size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + numberText(x[i]);
  return s + ")";
}

std::string shortenedInput(const std::string& text) {
  constexpr std::size_t kShown = 40;
  return text.size() > kShown ? text.substr(0, kShown) + "..." : text;
}

std::string quotedInput(const std::string& text) {
  return "'" + shortenedInput(text) + "'";
}

bool readFlag(const std::string& name, const std::string& text) {
  if (text == "1" || text == "true") return true;
  if (text == "0" || text == "false") return false;
  throw std::invalid_argument(name + ": expected 1, 0, true or false, got " + quotedInput(text));
}

std::uint64_t readCount(const std::string& name, const std::string& text, std::uint64_t min,
                        std::uint64_t max) {
  const std::string allowed = "a whole number from " + std::to_string(min) + " to " +
                              std::to_string(max) + ", got " + quotedInput(text);
  bool digits = !text.empty() && text.size() <= 20;
  for (char c : text) digits = digits && c >= '0' && c <= '9';
  if (!digits) throw std::invalid_argument(name + ": expected " + allowed);
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v < min || v > max)
    throw std::invalid_argument(name + ": expected " + allowed);
  return v;
}

bool RealRange::contains(double v) const {
  if (std::isnan(v)) return false;
  if (has_extra && v == extra) return true;
  const bool above_lo = lo_open ? v > lo : v >= lo;
  const bool below_hi = hi_open ? v < hi : v <= hi;
  return above_lo && below_hi;
}

std::string RealRange::describe() const {
  std::string d;
  if (std::isinf(lo) && std::isinf(hi)) {
    if (lo_open && hi_open) {
      d = "a finite number";
    } else {
      d = std::string("a number (or ") + (lo_open ? "inf" : hi_open ? "-inf" : "inf or -inf") + ")";
    }
  } else if (std::isinf(hi)) {
    d = "a number " + std::string(lo_open ? "> " : ">= ") + numberText(lo);
    if (!hi_open) d += " (or inf)";
  } else if (std::isinf(lo)) {
    d = "a number " + std::string(hi_open ? "< " : "<= ") + numberText(hi);
  } else {
    d = "a number in " + std::string(lo_open ? "(" : "[") + numberText(lo) + ", " + numberText(hi) +
        (hi_open ? ")" : "]");
  }
  if (has_extra) d += ", or " + numberText(extra);
  return d;
}

double readReal(const std::string& name, const std::string& text, const RealRange& range) {
  const std::string expected =
      name + ": expected " + range.describe() + ", got " + quotedInput(text);
  if (text.empty() || text.size() > 64) throw std::invalid_argument(expected);
  double v = 0;
  if (text == "inf" || text == "+inf") {
    v = std::numeric_limits<double>::infinity();
  } else if (text == "-inf") {
    v = -std::numeric_limits<double>::infinity();
  } else {
    // strtod also reads "nan", hex floats and "infinity"; only plain decimals get here.
    for (char c : text) {
      if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E'))
        throw std::invalid_argument(expected);
    }
    char* end = nullptr;
    errno = 0;
    v = std::strtod(text.c_str(), &end);
    // ERANGE with a finite result is gradual underflow (a denormal), which is still the number
    // written; with an infinite one it is overflow.
    if (end != text.c_str() + text.size() || (errno == ERANGE && std::isinf(v)))
      throw std::invalid_argument(expected);
  }
  if (!range.contains(v)) throw std::invalid_argument(expected);
  return v;
}

std::string formatReal(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // The shortest text that reads back as the same double: "0.1", not "0.10000000000000001".
  for (int digits = 6;; ++digits) {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s.precision(digits);
    s << value;
    if (digits >= std::numeric_limits<double>::max_digits10 ||
        std::strtod(s.str().c_str(), nullptr) == value) {
      return s.str();
    }
  }
}

bool isJsonNumber(const std::string& text) {
  // -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
  std::size_t i = 0;
  const std::size_t n = text.size();
  auto digits = [&] {
    const std::size_t from = i;
    while (i < n && text[i] >= '0' && text[i] <= '9') ++i;
    return i > from;
  };
  if (i < n && text[i] == '-') ++i;
  if (i < n && text[i] == '0') {
    ++i;
  } else if (!digits()) {
    return false;
  }
  if (i < n && text[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == n;
}

}  // namespace fdit
