#include "fdit/cli/number_checks.h"

#include <stdexcept>
#include <string>

namespace fdit::cli {
namespace {

// value_text's messages begin with the value's name; CLI11 puts the option's name first itself.
std::string withoutName(const std::invalid_argument& e) {
  const std::string m = e.what();
  const auto colon = m.find(": ");
  return colon == std::string::npos ? m : m.substr(colon + 2);
}

}  // namespace

CLI::Validator wholeNumber(std::uint64_t min, std::uint64_t max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        try {
          readCount("n", text, min, max);
        } catch (const std::invalid_argument& e) {
          return withoutName(e);
        }
        return {};
      },
      "", "whole number");
}

CLI::Validator realNumber(const RealRange& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        try {
          readReal("x", text, range);
        } catch (const std::invalid_argument& e) {
          return withoutName(e);
        }
        return {};
      },
      "", "real number");
}

}  // namespace fdit::cli
