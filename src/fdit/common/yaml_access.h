#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include "fdit/common/input_error.h"

namespace fdit {

// Typed access to a parsed YAML document that turns every mistake into an InputError naming
// the file, the line and column of the offending node, and what was expected there.
class YamlAccess {
 public:
  explicit YamlAccess(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  SourceLocation at(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;

  // Parses text; a syntax error becomes an InputError at the parser's position, and so does a
  // key given twice in one mapping (naming both lines).
  YAML::Node parse(const std::string& text) const;

  void requireMap(const YAML::Node& node, const std::string& what) const;
  // Rejects keys outside `allowed`, listing the allowed ones.
  void checkKeys(const YAML::Node& map, std::initializer_list<const char*> allowed,
                 const std::string& what) const;
  // A mapping's key as text: a key that is not a plain scalar (null, tagged empty, a list or
  // a mapping) is the user's mistake, where yaml-cpp's `as<std::string>()` would throw its own.
  std::string key(const YAML::Node& node, const std::string& what) const;
  // `map[key]`, or an error "missing <key> in <what>" at the map.
  YAML::Node require(const YAML::Node& map, const char* key, const std::string& what) const;

  double number(const YAML::Node& node, const std::string& what) const;
  double positive(const YAML::Node& node, const std::string& what) const;
  double nonNegative(const YAML::Node& node, const std::string& what) const;
  // 64 bits on every target (a long has 32 in WebAssembly).
  std::int64_t integer(const YAML::Node& node, const std::string& what) const;
  std::string text(const YAML::Node& node, const std::string& what) const;
  bool boolean(const YAML::Node& node, const std::string& what) const;
  // A sequence of numbers; `length` 0 accepts any non-empty length.
  std::vector<double> numbers(const YAML::Node& node, std::size_t length,
                              const std::string& what) const;

 private:
  void checkDuplicateKeys(const YAML::Node& node, std::set<std::size_t>& seen) const;

  std::string file_;
};

}  // namespace fdit
