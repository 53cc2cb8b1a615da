// What the reader refuses besides broken encodings (issue 12): values no run writes (NaN
// coordinates, empty or NaN bounds, an embedded scene that does not read back) and inputs
// beyond the documented limits (a record longer than FDIT_MAX_RECORD_BYTES, a compressed trace
// that expands more than FDIT_MAX_TRACE_EXPANSION times). Each is one InputError naming it.

#include <zstd.h>

#include "fdit/common/input_error.h"
#include "fdit/trace/byte_source.h"
#include "fdit/trace/replay.h"
#include "fdit/trace/trace_index.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

std::string errorOf(const std::string& path) {
  try {
    TraceReader reader(path);
    ReplayState state;
    Record r;
    RecordKey key;
    while (reader.advance(key)) decodeChecked(reader, state, r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The JSON trace with the first `from` after byte `after` replaced by `to`.
std::string edited(const std::string& bytes, const std::string& from, const std::string& to,
                   std::size_t after = 0) {
  std::string s = bytes;
  const auto at = s.find(from, after);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

class Values : public TraceTest {
 protected:
  void SetUp() override {
    TraceTest::SetUp();
    writeSynthetic("t.jsonl", smallSpec());
    bytes_ = slurp(file("t.jsonl"));
    header_end_ = bytes_.find('\n') + 1;
  }
  std::string check(const std::string& bytes) {
    spit(file("bad.jsonl"), bytes);
    return errorOf(file("bad.jsonl"));
  }
  std::string bytes_;
  std::size_t header_end_ = 0;
};

TEST_F(Values, ASampleCoordinateThatIsNotFiniteIsRefused) {
  for (const char* v : {"\"NaN\"", "\"Infinity\""}) {
    std::string bad = bytes_;
    const auto x = bad.find("\"x\":[", header_end_) + 5;
    bad.replace(x, bad.find(',', x) - x, v);  // the first sample's first coordinate
    const std::string msg = check(bad);
    EXPECT_NE(msg.find("(line 2): added[0].x has a coordinate that is not a finite number"),
              std::string::npos)
        << msg;
  }
}

TEST_F(Values, HeaderBoundsMustBeFiniteAndNotEmpty) {
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"\"lower\":[0", "\"lower\":[\"NaN\""},
        {"\"lower\":[0", "\"lower\":[1"}}) {
    const std::string msg = check(edited(bytes_, from, to));
    EXPECT_NE(msg.find("header: the bounds of axis 0 are not finite numbers with lower below "
                       "upper"),
              std::string::npos)
        << msg;
  }
}

TEST_F(Values, TheEmbeddedSceneMustReadBack) {
  const std::string msg = check(edited(bytes_, "dimension: ", "dimension: [oops] "));
  EXPECT_NE(
      msg.find("header: the scene embedded in the trace cannot be rebuilt: the embedded scene:"),
      std::string::npos)
      << msg;
  const std::string other = check(edited(bytes_, "dimension: 3", "dimension: 2"));
  EXPECT_NE(other.find("header: the scene embedded in the trace cannot be rebuilt"),
            std::string::npos)
      << other;
}

TEST_F(Values, ARecordLongerThanTheLimitIsRefusedWithoutReadingIt) {
  std::string bytes = bytes_.substr(0, header_end_) + "{\"type\":\"batch\",\"x\":\"";
  bytes.append((std::size_t(16) << 20) + 100, 'a');
  const std::string msg = check(bytes);
  EXPECT_NE(msg.find("(line 2): a line longer than the limit of 16 MiB for one trace record "
                     "(FDIT_MAX_RECORD_BYTES=<bytes> raises it)"),
            std::string::npos)
      << msg;
}

TEST_F(Values, AZstdBombStopsAtItsExpansionLimit) {
  const std::string zeros(std::size_t(80) << 20, '\0');
  std::string z(ZSTD_compressBound(zeros.size()), '\0');
  z.resize(ZSTD_compress(z.data(), z.size(), zeros.data(), zeros.size(), 19));
  ASSERT_LT(z.size(), 100000u);
  spit(file("bomb.jsonl.zst"), z);
  auto source = ByteSource::open(file("bomb.jsonl.zst"));
  std::vector<char> buf(1 << 20);
  try {
    while (source->read(buf.data(), buf.size()) > 0) {
    }
    FAIL() << "read it all";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("decompresses to more than 64 MiB from a file of"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("(FDIT_MAX_TRACE_EXPANSION=<times> raises it)"),
              std::string::npos)
        << e.what();
  }
}

// validate, info and render read a trace through the same checks: a query record missing a
// key fails the index that render and inspect build, as it fails validate.
TEST_F(Values, TheIndexRefusesWhatValidateRefuses) {
  const auto q = bytes_.find("\"type\":\"query\"");
  ASSERT_NE(q, std::string::npos);
  const std::string bad = edited(bytes_, "\"steps\":", "\"stepz\":", q);
  const std::string by_validate = check(bad);
  ASSERT_FALSE(by_validate.empty());
  try {
    IndexedTrace t(file("bad.jsonl"));
    FAIL() << "indexed";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), by_validate);
  }
}

}  // namespace
}  // namespace fdit::trace
