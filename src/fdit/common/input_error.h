#pragma once

#include <stdexcept>
#include <string>

namespace fdit {

// Where in a user's file a problem was found. Lines and columns are 1-based; 0 means "unknown"
// (e.g. a problem with the file as a whole, such as it being unreadable).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  std::string str() const;
};

// Bad input from a user: a scene, trace or recipe that is wrong. The message names the place
// and says what was expected; the CLI prints it as one line and exits with code 2.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace fdit
