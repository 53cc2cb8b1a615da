#pragma once

// Reading the fields of a JSON object strictly, for the records one program writes for another
// (the `fdit plan` result line, benchmark runs files): a field that is missing, unknown or of
// the wrong type is a std::invalid_argument naming it ("no field 'seed'", "unknown field
// 'sede'", "field 'solved' is not true or false"), never a default. Include in .cpp files only
// (nlohmann-json costs seconds a translation unit).

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace fdit {

class JsonFields {
 public:
  // `object` must outlive this; std::invalid_argument when it is not an object.
  explicit JsonFields(const nlohmann::json& object);

  // Every field is one of `known`, and each of `required` is there.
  void expectOnly(const std::vector<std::string>& known) const;
  void expectAll(const std::vector<std::string>& required) const;
  bool has(const std::string& name) const { return j_.contains(name); }

  std::string text(const std::string& name) const;
  bool flag(const std::string& name) const;
  double real(const std::string& name) const;
  std::optional<double> optionalReal(const std::string& name) const;  // null: none
  const nlohmann::json& object(const std::string& name) const;
  const nlohmann::json& array(const std::string& name) const;

  template <class T>
  T whole(const std::string& name) const {
    static_assert(std::is_integral_v<T>);
    const nlohmann::json& v = field(name, &nlohmann::json::is_number_integer, "a whole number");
    bool fits = false;
    if (v.is_number_unsigned()) {
      fits = v.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<T>::max());
    } else if constexpr (std::is_signed_v<T>) {
      fits = v.get<std::int64_t>() >= std::numeric_limits<T>::min();
    }
    if (!fits) throw std::invalid_argument("field '" + name + "' is out of range");
    return v.get<T>();
  }

 private:
  const nlohmann::json& field(const std::string& name, bool (nlohmann::json::*is)() const,
                              const char* what) const;
  const nlohmann::json& j_;
};

}  // namespace fdit
