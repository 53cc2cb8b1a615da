#include "fdit/common/json_parse.h"

#include <string>
#include <vector>

#include "fdit/common/value_text.h"

namespace fdit {
namespace {

// Walks the text again with SAX events only to name the member the parser stopped at; run on
// the failure path alone, so a good document is parsed once.
class PathFinder : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string path() const {
    std::string out;
    for (const Frame& f : frames_) {
      if (f.array) {
        out += '[' + std::to_string(f.count) + ']';
      } else if (!f.key.empty()) {
        if (!out.empty()) out += '.';
        out += f.key;
      }
    }
    return out;
  }

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return push(false); }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return true;
  }
  bool end_object() override { return pop(); }
  bool start_array(std::size_t) override { return push(true); }
  bool end_array() override { return pop(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }

 private:
  struct Frame {
    bool array;
    std::string key;
    std::size_t count = 0;
  };

  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().count;
    return true;
  }
  bool push(bool array) {
    frames_.push_back({array, {}, 0});
    return true;
  }
  bool pop() {
    frames_.pop_back();
    return value();
  }

  std::vector<Frame> frames_;
};

// nlohmann's messages start "[json.exception.parse_error.101] "; the tag means nothing to a user.
std::string withoutTag(const std::string& what) {
  const auto p = what.find("] ");
  return p == std::string::npos ? what : what.substr(p + 2);
}

template <class Json>
Json parse(std::string_view text) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw JsonTextError("not valid JSON: " + withoutTag(e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // 406: a number the lexer read but a double cannot hold; its text is in the message.
    PathFinder finder;
    nlohmann::json::sax_parse(text.begin(), text.end(), &finder);
    const std::string what = withoutTag(e.what());
    const auto first = what.find('\''), last = what.rfind('\'');
    const std::string number = first < last ? what.substr(first + 1, last - first - 1) : what;
    const std::string path = finder.path();
    throw JsonTextError((path.empty() ? std::string("a value") : "field '" + path + "'") +
                        ": the number " + quotedInput(number) +
                        " is outside the range of a double");
  }
}

}  // namespace

nlohmann::json parseJsonText(std::string_view text) {
  return parse<nlohmann::json>(text);
}

nlohmann::ordered_json parseOrderedJsonText(std::string_view text) {
  return parse<nlohmann::ordered_json>(text);
}

}  // namespace fdit
