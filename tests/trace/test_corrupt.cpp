// Damaged records and foreign schemas are clear errors naming the file, the byte and the line
// (or record); random damage never crashes the reader.

#include "fdit/common/input_error.h"
#include "fdit/common/rng.h"
#include "fdit/trace/binary_codec.h"
#include "fdit/trace/replay.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

std::string errorOf(const std::string& path) {
  try {
    readAll(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::size_t nthLineStart(const std::string& bytes, int n) {
  std::size_t p = 0;
  for (int i = 0; i < n; ++i) p = bytes.find('\n', p) + 1;
  return p;
}

TEST_F(TraceTest, ABrokenJsonLineNamesFileByteAndLine) {
  writeSynthetic("t.jsonl", smallSpec());
  std::string bytes = slurp(file("t.jsonl"));
  const std::size_t line5 = nthLineStart(bytes, 4);  // the fifth line
  bytes[bytes.find("\"iteration\"", line5) + 3] = '\x01';
  spit(file("t.jsonl"), bytes);
  const std::string msg = errorOf(file("t.jsonl"));
  EXPECT_EQ(
      msg.rfind(file("t.jsonl") + ": record at byte " + std::to_string(line5) + " (line 5): ", 0),
      0u)
      << msg;
  EXPECT_NE(msg.find("not valid JSON"), std::string::npos) << msg;
}

TEST_F(TraceTest, AMissingOrUnknownOrMistypedFieldIsNamed) {
  writeSynthetic("t.jsonl", smallSpec());
  const std::string good = slurp(file("t.jsonl"));
  const std::size_t line2 = nthLineStart(good, 1);
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"\"informed_measure\":", "\"informed_measurement\":", "missing field 'informed_measure'"},
      {"\"k\":", "\"k\":-", "field 'k': expected an integer from 0 to 4294967295, got -"},
      {"\"valid\":true", "\"valid\":1", "field 'added[0].valid': expected true or false"},
      {"\"wall_time\":0", "\"wall_time\":\"soon\"", "field 'wall_time': expected a number"},
      {"\"type\":\"batch\"", "\"type\":\"bunch\"", "unknown record type 'bunch'"},
      {"\"pruned\":[]", "\"pruned\":[],\"colour\":1", "unknown field 'colour'"},
  };
  for (const auto& c : cases) {
    std::string bytes = good;
    const std::size_t at = bytes.find(c.from, line2);
    ASSERT_NE(at, std::string::npos) << c.from;
    bytes.replace(at, c.from.size(), c.to);
    spit(file("bad.jsonl"), bytes);
    const std::string msg = errorOf(file("bad.jsonl"));
    EXPECT_NE(msg.find("record at byte " + std::to_string(line2) + " (line 2)"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
  }
}

// A fuzzer's find (the header of a quickstart trace with one number made 1.1e7709206174196999):
// nlohmann reads the number's text and then cannot hold it, which escaped as an internal error.
TEST_F(TraceTest, ANumberPastTheRangeOfADoubleNamesItsField) {
  writeSynthetic("t.jsonl", smallSpec());
  const std::string good = slurp(file("t.jsonl"));
  const std::size_t line2 = nthLineStart(good, 1);
  for (const std::string& from : {std::string("\"wall_time\":0"), std::string("\"k\":")}) {
    std::string bytes = good;
    const std::size_t at = bytes.find(from, line2);
    ASSERT_NE(at, std::string::npos) << from;
    bytes.replace(at, from.size(), from.substr(0, from.find(':') + 1) + "1.1417e7709206174196999");
    spit(file("bad.jsonl"), bytes);
    const std::string msg = errorOf(file("bad.jsonl"));
    const std::string field = from.substr(1, from.find('"', 1) - 1);
    EXPECT_NE(msg.find("record at byte " + std::to_string(line2) + " (line 2)"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("'" + field + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outside the range of a double"), std::string::npos) << msg;
  }
}

TEST_F(TraceTest, ADamagedBinaryFrameFailsItsChecksum) {
  writeSynthetic("t.fdtrace", smallSpec());
  std::string bytes = slurp(file("t.fdtrace"));
  // Walk to the third event frame and flip a byte in its body.
  std::size_t at = kBinaryMagic.size();
  for (int i = 0; i < 4; ++i) at += kFrameHeaderSize + readFrameHeader(&bytes[at]).body_size;
  bytes[at + kFrameHeaderSize + 5] ^= 0x10;
  spit(file("t.fdtrace"), bytes);
  const std::string msg = errorOf(file("t.fdtrace"));
  EXPECT_NE(msg.find(": record at byte " + std::to_string(at) + " (record 4): checksum mismatch"),
            std::string::npos)
      << msg;
}

TEST_F(TraceTest, AnotherSchemaIsRefusedNamingBoth) {
  Header h = syntheticHeader(smallSpec());
  h.schema = "fdit-trace/2";
  std::string json;
  appendJson(json, h);
  spit(file("v2.jsonl"), json);
  std::string bin(kBinaryMagic);
  appendBinary(bin, h);
  spit(file("v2.fdtrace"), bin);
  for (const char* name : {"v2.jsonl", "v2.fdtrace"}) {
    const std::string msg = errorOf(file(name));
    EXPECT_NE(msg.find("schema 'fdit-trace/2' is not supported; this build reads 'fdit-trace/1'"),
              std::string::npos)
        << msg;
  }
}

TEST_F(TraceTest, FilesThatAreNoTraceSaySo) {
  spit(file("empty.jsonl"), "");
  EXPECT_NE(errorOf(file("empty.jsonl")).find("the file is empty"), std::string::npos);
  spit(file("yaml.jsonl"), "name: corridor\n");
  EXPECT_NE(errorOf(file("yaml.jsonl")).find("not a fdit trace"), std::string::npos);
  spit(file("event.jsonl"), "{\"type\":\"batch\",\"seq\":0}\n");
  EXPECT_NE(errorOf(file("event.jsonl")).find("not a fdit trace header"), std::string::npos);
  EXPECT_NE(errorOf(file("missing.jsonl")).find("cannot read the trace"), std::string::npos);
}

TEST_F(TraceTest, RecordsOutOfOrderAreErrors) {
  writeSynthetic("t.jsonl", smallSpec());
  std::string bytes = slurp(file("t.jsonl"));
  const std::size_t line3 = nthLineStart(bytes, 2);
  bytes.replace(bytes.find("\"seq\":1,", line3), 8, "\"seq\":7,");
  spit(file("t.jsonl"), bytes);
  EXPECT_NE(errorOf(file("t.jsonl")).find("(line 3): seq 7 where 1 was expected"),
            std::string::npos);
}

// Each damaged copy either reads (a changed digit is still a number) or fails with InputError
// (or a ReplayError when replayed); nothing else, and never a crash.
TEST_F(TraceTest, RandomDamageNeverCrashes) {
  StableRng rng(99);
  for (const auto& ext : allExtensions()) {
    TraceWriterOptions options;
    options.flush_bytes = 512;
    writeSynthetic("t" + ext, smallSpec(), options);
    const std::string good = slurp(file("t" + ext));
    int errors = 0;
    for (int trial = 0; trial < 300; ++trial) {
      std::string bytes = good;
      const int flips = 1 + static_cast<int>(rng.next() % 4);
      for (int f = 0; f < flips; ++f) {
        bytes[rng.next() % bytes.size()] ^= static_cast<char>(1 + rng.next() % 255);
      }
      if (trial % 10 == 0) bytes.resize(rng.next() % bytes.size());
      spit(file("fuzz" + ext), bytes);
      try {
        TraceReader reader(file("fuzz" + ext));
        ReplayState state;
        Record r;
        while (reader.next(r)) state.apply(r);
      } catch (const InputError&) {
        ++errors;
      } catch (const ReplayError&) {
        ++errors;
      }
    }
    EXPECT_GT(errors, 100) << ext;
  }
}

}  // namespace
}  // namespace fdit::trace
