// Every way a JSON text can fail is one JsonTextError that says where.

#include <gtest/gtest.h>

#include "fdit/common/json_parse.h"

namespace fdit {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseJsonText(text);
  } catch (const JsonTextError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonParse, ReadsAGoodDocumentWithItsNumbers) {
  const nlohmann::json j = parseJsonText(R"({"a":[1,2.5,{"b":-1e308}]})");
  EXPECT_DOUBLE_EQ(j["a"][2]["b"].get<double>(), -1e308);
  EXPECT_EQ(parseOrderedJsonText(R"({"z":1,"a":2})").begin().key(), "z");
}

TEST(JsonParse, ANumberPastADoubleNamesTheMemberThatHoldsIt) {
  EXPECT_EQ(errorOf(R"({"a":1,"b":1e400})"),
            "field 'b': the number '1e400' is outside the range of a double");
  EXPECT_EQ(errorOf(R"({"a":[0,{"c":[5,6,-2e999]}]})"),
            "field 'a[1].c[2]': the number '-2e999' is outside the range of a double");
  EXPECT_EQ(errorOf("[[],{},7e7777]"),
            "field '[2]': the number '7e7777' is outside the range of a double");
  EXPECT_EQ(errorOf("1e400"), "a value: the number '1e400' is outside the range of a double");
}

TEST(JsonParse, AHugeNumberIsCutInTheMessage) {
  const std::string msg = errorOf("{\"x\":1" + std::string(5000, '0') + "e999999}");
  EXPECT_LT(msg.size(), 120u) << msg;
  EXPECT_NE(msg.find("field 'x'"), std::string::npos) << msg;
}

TEST(JsonParse, ASyntaxErrorSaysWhereWithoutNlohmannsTag) {
  const std::string msg = errorOf(R"({"a":})");
  EXPECT_EQ(msg.rfind("not valid JSON: ", 0), 0u) << msg;
  EXPECT_EQ(msg.find("json.exception"), std::string::npos) << msg;
  EXPECT_NE(msg.find("column 6"), std::string::npos) << msg;
}

}  // namespace
}  // namespace fdit
