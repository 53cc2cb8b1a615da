#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

namespace fdit {

// A JSON text that could not be read. The message says what is wrong and where: the byte of a
// syntax error, or the member holding a number past the range of a double (which nlohmann
// reports as out_of_range.406 with no place), e.g. "field 'axes[2]': the number 1e400 is
// outside the range of a double".
class JsonTextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses one whole JSON document; every failure is a JsonTextError, never an exception of
// nlohmann's, so a caller has one error to turn into its file and line.
nlohmann::json parseJsonText(std::string_view text);
nlohmann::ordered_json parseOrderedJsonText(std::string_view text);

}  // namespace fdit
