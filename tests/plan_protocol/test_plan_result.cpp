// The result line of `fdit plan --json`: what is written reads back the same, and reading is
// strict (a missing, unknown or mistyped field is an error that names it and shows the line).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fdit/plan_protocol/plan_result.h"
#include "support/plan_results.h"

namespace fdit {
namespace {

using plan_protocol::decodeResultLine;
using plan_protocol::encodeResultLine;

std::string refusal(const std::string& line) {
  try {
    decodeResultLine(line);
  } catch (const plan_protocol::ResultLineError& e) {
    return e.what();
  }
  return "(read)";
}

std::string edited(const std::string& line, const std::string& field, const nlohmann::json& v) {
  nlohmann::json j = nlohmann::json::parse(line);
  j[field] = v;
  return j.dump();
}

TEST(PlanResult, ALineReadsBackAsItWasWritten) {
  for (const auto& result : {test::solvedResult(), test::unsolvedResult()}) {
    const std::string line = encodeResultLine(result);
    const auto back = decodeResultLine(line);
    EXPECT_EQ(back.planner, result.planner);
    EXPECT_EQ(back.seed, result.seed);
    EXPECT_EQ(back.solved, result.solved);
    EXPECT_EQ(back.t_init, result.t_init);
    EXPECT_EQ(back.c_final, result.c_final);
    EXPECT_EQ(back.solutions, result.solutions);
    EXPECT_EQ(back.states, result.states);
    EXPECT_EQ(back.progress.size(), result.progress.size());
    EXPECT_EQ(encodeResultLine(back), line);
  }
}

TEST(PlanResult, FieldsAreInTheirOrderAndNumbersStayNumbers) {
  const nlohmann::ordered_json j =
      nlohmann::ordered_json::parse(encodeResultLine(test::solvedResult()));
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, plan_protocol::resultFields());
  EXPECT_TRUE(j["progress"]["batches"].is_number_integer());
  EXPECT_TRUE(j["parameters"]["rewire_factor"].is_number_float());
  EXPECT_EQ(j["parameters"]["suboptimality_factor"], "inf");  // no JSON number for it
  EXPECT_TRUE(nlohmann::json::parse(encodeResultLine(test::unsolvedResult()))["c_init"].is_null());
}

TEST(PlanResult, AMissingUnknownOrMistypedFieldIsAnErrorWithTheLine) {
  const std::string line = encodeResultLine(test::solvedResult());
  nlohmann::json missing = nlohmann::json::parse(line);
  missing.erase("seed");
  const std::string m = refusal(missing.dump());
  EXPECT_EQ(m.rfind("no field 'seed', in the result line {", 0), 0u) << m;
  EXPECT_NE(m.find("\"planner\":\"fdit\""), std::string::npos) << m;

  EXPECT_NE(refusal(edited(line, "sede", 3)).find("unknown field 'sede'"), std::string::npos);
  EXPECT_NE(refusal(edited(line, "solved", "yes")).find("field 'solved' is not true or false"),
            std::string::npos);
  EXPECT_NE(refusal(edited(line, "seed", -1)).find("field 'seed' is out of range"),
            std::string::npos);
  EXPECT_NE(refusal(edited(line, "states", 1.5)).find("field 'states' is not a whole number"),
            std::string::npos);
  EXPECT_NE(refusal(edited(line, "solutions", nlohmann::json::parse("[[1]]")))
                .find("not [seconds, cost]"),
            std::string::npos);
  EXPECT_NE(refusal(edited(line, "progress", nlohmann::json::parse(R"({"x":[1]})")))
                .find("field 'progress.x' is not a number, text or null"),
            std::string::npos);
  EXPECT_NE(refusal("[1]").find("not a JSON object"), std::string::npos);
  EXPECT_NE(refusal("{\"planner\":").find("in the result line {\"planner\":"), std::string::npos);
  // A long line is shown by its start only.
  const std::string long_line = edited(line, "planner", std::string(5000, 'x'));
  EXPECT_LT(refusal(edited(long_line, "sede", 1)).size(), 400u);
}

TEST(PlanResult, AProgressTextIsANumberWhereItIsOne) {
  using plan_protocol::progressValue;
  using plan_protocol::Scalar;
  EXPECT_EQ(progressValue("12"), Scalar(std::int64_t{12}));
  EXPECT_EQ(progressValue("2.500000"), Scalar(2.5));
  EXPECT_EQ(progressValue("inf"), Scalar(nullptr));
  EXPECT_EQ(progressValue("ready"), Scalar(std::string("ready")));
}

}  // namespace
}  // namespace fdit
