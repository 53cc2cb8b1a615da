#include "fdit/common/json_fields.h"

#include <algorithm>

namespace fdit {

using Json = nlohmann::json;

JsonFields::JsonFields(const Json& object) : j_(object) {
  if (!j_.is_object()) throw std::invalid_argument("not a JSON object");
}

void JsonFields::expectOnly(const std::vector<std::string>& known) const {
  for (const auto& [key, value] : j_.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw std::invalid_argument("unknown field '" + key + "'");
    }
  }
}

void JsonFields::expectAll(const std::vector<std::string>& required) const {
  for (const std::string& name : required) {
    if (!j_.contains(name)) throw std::invalid_argument("no field '" + name + "'");
  }
}

const Json& JsonFields::field(const std::string& name, bool (Json::*is)() const,
                              const char* what) const {
  const auto it = j_.find(name);
  if (it == j_.end()) throw std::invalid_argument("no field '" + name + "'");
  if (!((*it).*is)()) throw std::invalid_argument("field '" + name + "' is not " + what);
  return *it;
}

std::string JsonFields::text(const std::string& name) const {
  return field(name, &Json::is_string, "text").get<std::string>();
}

bool JsonFields::flag(const std::string& name) const {
  return field(name, &Json::is_boolean, "true or false").get<bool>();
}

double JsonFields::real(const std::string& name) const {
  return field(name, &Json::is_number, "a number").get<double>();
}

std::optional<double> JsonFields::optionalReal(const std::string& name) const {
  const auto it = j_.find(name);
  if (it != j_.end() && it->is_null()) return std::nullopt;
  return real(name);
}

const Json& JsonFields::object(const std::string& name) const {
  return field(name, &Json::is_object, "an object");
}

const Json& JsonFields::array(const std::string& name) const {
  return field(name, &Json::is_array, "a list");
}

}  // namespace fdit
