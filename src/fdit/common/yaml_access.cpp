#include "fdit/common/yaml_access.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>

#include "fdit/common/value_text.h"

namespace fdit {
namespace {

// A user's text in a message: only its start, so a file read by mistake is not echoed.
std::string quoted(const std::string& text) {
  constexpr std::size_t kShown = 40;
  std::string s = text.size() > kShown ? text.substr(0, kShown) + "..." : text;
  for (char& c : s) c = c == '\n' || c == '\r' || c == '\t' ? ' ' : c;
  return "'" + s + "'";
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return quoted(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size());
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "an undefined value";
  }
}

}  // namespace

SourceLocation YamlAccess::at(const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {file_, 0, 0};
  return {file_, mark.line + 1, mark.column + 1};
}

void YamlAccess::fail(const YAML::Node& node, const std::string& message) const {
  throw InputError(at(node), message);
}

// Every mapping in the document holds each key once; yaml-cpp would keep the first silently.
// Nodes reached again through an alias are walked once (by their position in the text), so
// nested aliases cannot make the walk exponential.
void YamlAccess::checkDuplicateKeys(const YAML::Node& node, std::set<std::size_t>& seen) const {
  if (!node.IsMap() && !node.IsSequence()) return;
  if (!node.Mark().is_null() && !seen.insert(static_cast<std::size_t>(node.Mark().pos)).second) {
    return;
  }
  if (node.IsSequence()) {
    for (const auto& item : node) checkDuplicateKeys(item, seen);
    return;
  }
  std::map<std::string, YAML::Node> keys;
  for (const auto& kv : node) {
    if (kv.first.IsScalar()) {
      const auto [it, fresh] = keys.emplace(kv.first.Scalar(), kv.first);
      if (!fresh) {
        fail(kv.first, "duplicate key " + quoted(kv.first.Scalar()) + " (first at line " +
                           std::to_string(at(it->second).line) + "): give each key once");
      }
    }
    checkDuplicateKeys(kv.first, seen);
    checkDuplicateKeys(kv.second, seen);
  }
}

YAML::Node YamlAccess::parse(const std::string& text) const {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({file_, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
  std::set<std::size_t> seen;
  checkDuplicateKeys(root, seen);
  return root;
}

void YamlAccess::requireMap(const YAML::Node& node, const std::string& what) const {
  if (!node.IsMap())
    fail(node, "expected " + what + " to be a mapping (key: value), got " + describe(node));
}

void YamlAccess::checkKeys(const YAML::Node& map, std::initializer_list<const char*> allowed,
                           const std::string& what) const {
  for (const auto& kv : map) {
    const std::string key = this->key(kv.first, what);
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(kv.first, "unknown key " + quoted(key) + " in " + what + "; expected one of: " + list);
    }
  }
}

std::string YamlAccess::key(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, "expected a plain key in " + what + ", got " + describe(node));
  return node.Scalar();
}

YAML::Node YamlAccess::require(const YAML::Node& map, const char* key,
                               const std::string& what) const {
  YAML::Node v = map[key];
  if (!v) fail(map, "missing '" + std::string(key) + "' in " + what);
  return v;
}

double YamlAccess::number(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, "expected a number for " + what + ", got " + describe(node));
  // README, "Numbers are read strictly": a plain (unquoted) decimal number, as --set reads
  // one: no hex (0x10), no quoted text ("0.5"), no inf or nan, nothing past a double's range.
  if (node.Tag() == "!") {
    fail(node, "expected a number for " + what + ", got the quoted text " + describe(node) +
                   " (write numbers without quotes)");
  }
  try {
    return readReal(what, node.Scalar(), RealRange::finite());
  } catch (const std::invalid_argument&) {
    fail(node, "expected a finite number for " + what + ", got " + describe(node));
  }
}

double YamlAccess::positive(const YAML::Node& node, const std::string& what) const {
  const double v = number(node, what);
  if (!(v > 0)) fail(node, "expected a positive number for " + what + ", got " + describe(node));
  return v;
}

double YamlAccess::nonNegative(const YAML::Node& node, const std::string& what) const {
  const double v = number(node, what);
  if (v < 0) fail(node, "expected a non-negative number for " + what + ", got " + describe(node));
  return v;
}

std::int64_t YamlAccess::integer(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, "expected an integer for " + what + ", got " + describe(node));
  if (node.Tag() == "!") {
    fail(node, "expected an integer for " + what + ", got the quoted text " + describe(node) +
                   " (write numbers without quotes)");
  }
  const std::string& s = node.Scalar();
  // Decimal digits with an optional minus, as --set reads a count.
  const std::size_t digits = !s.empty() && s[0] == '-' ? 1 : 0;
  bool ok = s.size() > digits && s.size() <= 20;
  for (std::size_t i = digits; i < s.size(); ++i) ok = ok && s[i] >= '0' && s[i] <= '9';
  char* end = nullptr;
  errno = 0;
  const long long v = ok ? std::strtoll(s.c_str(), &end, 10) : 0;
  if (!ok || end != s.c_str() + s.size() || errno == ERANGE) {
    fail(node, "expected an integer for " + what + ", got " + describe(node));
  }
  return v;
}

std::string YamlAccess::text(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, "expected a string for " + what + ", got " + describe(node));
  return node.Scalar();
}

bool YamlAccess::boolean(const YAML::Node& node, const std::string& what) const {
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
  }
  fail(node, "expected true or false for " + what + ", got " + describe(node));
}

std::vector<double> YamlAccess::numbers(const YAML::Node& node, std::size_t length,
                                        const std::string& what) const {
  const std::string expected =
      length ? "a list of " + std::to_string(length) + " numbers" : "a list of numbers";
  if (!node.IsSequence() || node.size() == 0 || (length && node.size() != length)) {
    fail(node, "expected " + expected + " for " + what + ", got " + describe(node));
  }
  std::vector<double> out;
  out.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    out.push_back(number(node[i], what + "[" + std::to_string(i) + "]"));
  }
  return out;
}

}  // namespace fdit
