// Reading values a user typed: each mistake is refused with the name, the text and the range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fdit/common/value_text.h"

namespace fdit {
namespace {

std::string refusal(const std::function<void()>& read) {
  try {
    read();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ValueText, FlagsAreOneZeroTrueOrFalseOnly) {
  EXPECT_TRUE(readFlag("f", "1"));
  EXPECT_TRUE(readFlag("f", "true"));
  EXPECT_FALSE(readFlag("f", "0"));
  EXPECT_FALSE(readFlag("f", "false"));
  for (const char* bad : {"2", "nan", "yes", "", " 1", "TRUE"}) {
    EXPECT_EQ(refusal([&] { readFlag("force", bad); }),
              std::string("force: expected 1, 0, true or false, got '") + bad + "'");
  }
}

TEST(ValueText, CountsAreDecimalDigitsInRangeWithoutWrapping) {
  EXPECT_EQ(readCount("k", "0", 0, 10), 0u);
  EXPECT_EQ(readCount("k", "10", 0, 10), 10u);
  EXPECT_EQ(readCount("k", "4294967296", 0, std::numeric_limits<std::uint64_t>::max()),
            4294967296u);
  for (const char* bad : {"-1", "11", "1e3", "3.0", "+3", "", "0x10", "99999999999999999999999"}) {
    EXPECT_EQ(refusal([&] { readCount("max_steps", bad, 0, 10); }),
              std::string("max_steps: expected a whole number from 0 to 10, got '") + bad + "'");
  }
}

TEST(ValueText, RealsRefuseNanAndWhatTheRangeLeavesOut) {
  EXPECT_EQ(readReal("r", "0.5", RealRange::between(0, 1)), 0.5);
  EXPECT_EQ(readReal("r", "1e-3", RealRange::above(0)), 1e-3);
  EXPECT_TRUE(std::isinf(readReal("r", "inf", RealRange::atLeast(1).orInfinity())));
  EXPECT_EQ(readReal("r", "-1", RealRange::atLeast(0).orValue(-1)), -1);
  EXPECT_EQ(refusal([] { readReal("phi_max", "nan", RealRange::atLeast(0)); }),
            "phi_max: expected a number >= 0, got 'nan'");
  EXPECT_EQ(refusal([] {
              readReal("v_min", "0", {0, 1, true, false});
            }),
            "v_min: expected a number in (0, 1], got '0'");
  EXPECT_EQ(refusal([] { readReal("r", "inf", RealRange::atLeast(1)); }),
            "r: expected a number >= 1, got 'inf'");
  EXPECT_EQ(refusal([] { readReal("r", "1e999", RealRange::atLeast(1)); }),
            "r: expected a number >= 1, got '1e999'");
  EXPECT_EQ(refusal([] { readReal("r", "0x1p3", RealRange::atLeast(1)); }),
            "r: expected a number >= 1, got '0x1p3'");
  EXPECT_EQ(refusal([] { readReal("falloff", "-2", RealRange::atLeast(0).orValue(-1)); }),
            "falloff: expected a number >= 0, or -1, got '-2'");
}

TEST(ValueText, LongTextIsQuotedOnlyInPart) {
  const std::string message = refusal([] { readFlag("f", std::string(300, '9')); });
  EXPECT_LT(message.size(), 120u) << message;
}

TEST(ValueText, RealsAreWrittenShortAndReadBackExactly) {
  EXPECT_EQ(formatReal(0.1), "0.1");
  EXPECT_EQ(formatReal(1.001), "1.001");
  EXPECT_EQ(formatReal(-1), "-1");
  EXPECT_EQ(formatReal(std::numeric_limits<double>::infinity()), "inf");
  for (double v : {0.1 + 0.2, 1.0 / 3, 6.02214076e23, 5e-324}) {
    EXPECT_EQ(readReal("x", formatReal(v), {}), v) << formatReal(v);
  }
}

TEST(ValueText, JsonNumbersAreTheTextsJsonWritesAsNumbers) {
  for (const char* yes : {"0", "-1", "200", "0.1", "1.001", "1e-05", "-2.5E+3", "0e0"}) {
    EXPECT_TRUE(isJsonNumber(yes)) << yes;
  }
  for (const char* no : {"", "-", "inf", "-inf", "nan", "+1", "01", ".5", "1.", "1e", "0x1f", "1 ",
                         " 1", "k_total", "1,5"}) {
    EXPECT_FALSE(isJsonNumber(no)) << no;
  }
}

TEST(ValueText, ChoicesNameEveryWord) {
  const std::vector<std::pair<const char*, int>> words{{"axis", 0}, {"oriented", 1}};
  EXPECT_EQ(readChoice("ellipse", "oriented", words), 1);
  EXPECT_EQ(refusal([&] { readChoice("ellipse", "round", words); }),
            "ellipse: expected one of axis, oriented, got 'round'");
}

}  // namespace
}  // namespace fdit
