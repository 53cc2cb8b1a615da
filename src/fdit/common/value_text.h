#pragma once

// Reading a value a user typed (a planner parameter, a recipe setting), once, at the edge.
// Every mistake throws std::invalid_argument whose message names the value, the text and what
// is allowed, e.g. "max_steps: expected a whole number from 0 to 100, got '-1'". Nothing wraps,
// truncates or rounds: "1e9" is not a count, "2" is not a flag, "nan" is not a number.

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fdit {

// A user's text as a message quotes it: at most its first 40 characters, then "...", in single
// quotes. A pasted megabyte or a 300-digit number never fills the terminal.
std::string quotedInput(const std::string& text);
// The same cut, without the quotes ("--size 12x: ..." names an option and its text).
std::string shortenedInput(const std::string& text);

// 1 | 0 | true | false.
bool readFlag(const std::string& name, const std::string& text);

// A whole number in [min, max], written in decimal digits (no sign, exponent or point).
std::uint64_t readCount(const std::string& name, const std::string& text, std::uint64_t min,
                        std::uint64_t max);

// The real numbers a value may take: [lo, hi], either end open, plus one extra value that
// means something else (e.g. -1 for "the default rule"). Infinity passes only where hi is
// infinite and closed; NaN never does.
struct RealRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool has_extra = false;
  double extra = 0;

  static RealRange atLeast(double lo) { return {lo, kInf, false, true}; }
  static RealRange above(double lo) { return {lo, kInf, true, true}; }
  static RealRange between(double lo, double hi) { return {lo, hi}; }
  static RealRange finite() { return {-kInf, kInf, true, true}; }
  RealRange orInfinity() const { return {lo, hi, lo_open, false, has_extra, extra}; }
  RealRange orValue(double v) const { return {lo, hi, lo_open, hi_open, true, v}; }
  bool contains(double v) const;
  std::string describe() const;  // "a number >= 1 (or inf)", "a number in (0, 1]"

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

double readReal(const std::string& name, const std::string& text, const RealRange& range);

// One of a fixed set of words.
template <class T>
T readChoice(const std::string& name, const std::string& text,
             const std::vector<std::pair<const char*, T>>& choices) {
  std::string list;
  for (const auto& [word, value] : choices) {
    if (text == word) return value;
    list += (list.empty() ? "" : ", ") + std::string(word);
  }
  throw std::invalid_argument(name + ": expected one of " + list + ", got " + quotedInput(text));
}

// A number as a message shows it, to 6 significant digits: "0.15", "1e+06", "inf".
std::string numberText(double value);
// A point as a message shows it: "(0.1, 0.15)", each coordinate as numberText.
std::string pointText(const std::vector<double>& x);

// The text a value is written back as; readReal(formatReal(x)) == x.
std::string formatReal(double value);

// Whether `text` is a number as JSON writes one ("-1", "0.1", "1e-05"; not "inf", "+1", "01",
// ".5"), so that a record may hold a parameter's text as a JSON number that reads back the same.
bool isJsonNumber(const std::string& text);

}  // namespace fdit
