// Shell quoting for the command lines fdit shows: plain words stay as they are, and every word,
// however awkward, reaches a program through `sh -c` exactly as it was.

#include <gtest/gtest.h>

#include "fdit/process/child_process.h"
#include "fdit/process/shell_quote.h"

namespace fdit::process {
namespace {

// What `sh -c` passes on as separate words when given `line` after printf.
std::string throughShell(const std::string& line) {
  const Result r = run({{"sh", "-c", "printf '[%s]' " + line}, "", 0, 2});
  EXPECT_TRUE(r.ok()) << line << ": " << r.describe() << "\n" << r.output;
  return r.output;
}

const std::vector<std::string> kAwkward = {
    "two words",  "it's",   "\"double\"", "$HOME",       "$(echo no)", "`echo no`",
    "a\nnewline", "",       "tab\there",  "back\\slash", "*",          "~",
    "#hash",      "a;b|c&", "'",          "''",          "x=1 y",      "!bang"};

TEST(ShellQuote, PlainWordsAreLeftAsTheyAre) {
  for (const std::string w : {"fdit", "--set", "samples_per_batch=40", "scenes/dw-r4.yaml",
                              "-1.5,2", "a:b", "user@host", "50%", "x+y"}) {
    EXPECT_EQ(shellQuote(w), w);
  }
}

TEST(ShellQuote, OtherWordsAreSingleQuoted) {
  EXPECT_EQ(shellQuote(""), "''");
  EXPECT_EQ(shellQuote("two words"), "'two words'");
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuote("$HOME"), "'$HOME'");
}

TEST(ShellQuote, EveryWordRoundTripsThroughTheShell) {
  for (const std::string& w : kAwkward) {
    EXPECT_EQ(throughShell(shellQuote(w)), "[" + w + "]") << shellQuote(w);
  }
}

TEST(ShellQuote, ALineIsTheWordsTheShellSplitsItInto) {
  std::string expected;
  for (const std::string& w : kAwkward) expected += "[" + w + "]";
  EXPECT_EQ(throughShell(shellLine(kAwkward)), expected) << shellLine(kAwkward);
  EXPECT_EQ(shellLine({"fdit", "plan", "--scene", "my scene.yaml"}),
            "fdit plan --scene 'my scene.yaml'");
  EXPECT_EQ(shellLine({}), "");
}

}  // namespace
}  // namespace fdit::process
