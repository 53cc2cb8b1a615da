// A trace cut short (a crash, a kill, a full disk) reads up to its last whole record and says
// it was cut: checked at every byte offset of a small trace, and with a writer killed by SIGKILL.

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "fdit/common/input_error.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

// The one temporary "<path>.<random>.partial" a writer left beside `path`; "" if not one.
std::string partialBeside(const std::string& path) {
  const std::filesystem::path target(path);
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(target.parent_path())) {
    const std::string name = e.path().filename().string();
    const std::string stem = target.filename().string() + ".";
    if (name.rfind(stem, 0) == 0 && name.size() > stem.size() + 8 &&
        name.compare(name.size() - 8, 8, ".partial") == 0) {
      found.push_back(e.path().string());
    }
  }
  return found.size() == 1 ? found[0] : "";
}

class Truncation : public TraceTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(Truncation, EveryPrefixReadsItsWholeRecordsAndSaysItWasCut) {
  auto spec = smallSpec();
  spec.batches = 2;
  spec.queries_per_batch = 2;
  TraceWriterOptions options;
  options.flush_bytes = 256;  // many zstd frames, so cuts land inside and between them
  writeSynthetic("full" + GetParam(), spec, options);
  const std::string bytes = slurp(file("full" + GetParam()));
  const std::vector<Record> all = readAll(file("full" + GetParam()));
  ASSERT_GT(all.size(), 8u);

  std::size_t header_errors = 0, best = 0;
  const std::string cut = file("cut" + GetParam());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    spit(cut, bytes.substr(0, n));
    try {
      TraceReader reader(cut);
      std::size_t k = 0;
      Record r;
      while (reader.next(r)) {
        ASSERT_LT(k, all.size());
        ASSERT_EQ(canonical(r), canonical(all[k])) << "cut at " << n;
        ++k;
      }
      EXPECT_TRUE(reader.truncated()) << "cut at " << n;
      if (GetParam().find(".zst") == std::string::npos) {
        EXPECT_LE(reader.truncatedAt(), n);
      }
      best = std::max(best, k);
    } catch (const InputError& e) {
      // Only a cut inside the header (or the magic / the first zstd block) may fail to open.
      EXPECT_EQ(best, 0u) << "cut at " << n << ": " << e.what();
      ++header_errors;
    }
  }
  EXPECT_GT(header_errors, 0u);
  EXPECT_GE(best + 1, all.size());  // the longest prefix misses at most the end record
}

INSTANTIATE_TEST_SUITE_P(Encodings, Truncation, ::testing::ValuesIn(allExtensions()),
                         extensionName);

TEST_F(TraceTest, CutJsonReportsTheOffsetOfTheCutRecord) {
  writeSynthetic("full.jsonl", smallSpec());
  const std::string bytes = slurp(file("full.jsonl"));
  // Cut in the middle of the fourth line: three whole records (header + 2 events).
  std::size_t line_start = 0;
  for (int i = 0; i < 3; ++i) line_start = bytes.find('\n', line_start) + 1;
  spit(file("cut.jsonl"), bytes.substr(0, line_start + 10));
  TraceReader reader(file("cut.jsonl"));
  Record r;
  int n = 0;
  while (reader.next(r)) ++n;
  EXPECT_EQ(n, 2);
  EXPECT_TRUE(reader.truncated());
  EXPECT_EQ(reader.truncatedAt(), line_start);
}

TEST_F(TraceTest, AWholeTraceIsNotTruncated) {
  for (const auto& ext : allExtensions()) {
    writeSynthetic("t" + ext, smallSpec());
    bool truncated = true;
    readAll(file("t" + ext), &truncated);
    EXPECT_FALSE(truncated) << ext;
  }
}

// The child writes a batch (flushed), then queries (buffered, never flushed), then dies by
// SIGKILL: the trace's name is still free, and the .partial beside it holds exactly the header
// and the batch.
TEST_F(TraceTest, AWriterKilledBySigkillLeavesItsFlushedRecords) {
  for (const auto& ext : allExtensions()) {
    const std::string path = file("killed" + ext);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      auto spec = smallSpec();
      TraceWriter w(path, syntheticHeader(spec));
      Recorder rec;
      emitSyntheticRun(spec, rec);
      w.write(rec.records[0].event);  // the first batch: flushed
      w.write(rec.records[1].event);  // a query: still in the buffer
      w.write(rec.records[2].event);
      kill(getpid(), SIGKILL);
      _exit(3);  // not reached
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << ext;
    EXPECT_FALSE(std::filesystem::exists(path)) << ext;
    const std::string partial = partialBeside(path);
    ASSERT_FALSE(partial.empty()) << ext;
    bool truncated = false;
    const auto got = readAll(partial, &truncated);
    ASSERT_EQ(got.size(), 1u) << ext;
    EXPECT_TRUE(std::holds_alternative<BatchEvent>(got[0].event));
    EXPECT_TRUE(truncated) << ext;
  }
}

}  // namespace
}  // namespace fdit::trace

namespace fdit::trace {
namespace {

TEST_F(TraceTest, TheWriterThreadWritesTheSameBytes) {
  for (const auto& ext : allExtensions()) {
    TraceWriterOptions threaded, inline_;
    threaded.flush_bytes = inline_.flush_bytes = 2048;
    threaded.background = true;
    inline_.background = false;
    writeSynthetic("a" + ext, smallSpec(), threaded);
    writeSynthetic("b" + ext, smallSpec(), inline_);
    EXPECT_EQ(slurp(file("a" + ext)), slurp(file("b" + ext))) << ext;
  }
}

// A write that fails on the writer's thread (here: past the file size limit) reaches the
// caller as an exception naming the trace, not a silent loss or a crash.
TEST_F(TraceTest, AWriteErrorOnTheWriterThreadReachesTheCaller) {
  const std::string path = file("big.fdtrace");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG
    rlimit limit{16384, 16384};
    setrlimit(RLIMIT_FSIZE, &limit);
    auto spec = smallSpec();
    spec.queries_per_batch = 200;
    TraceWriterOptions options;
    options.flush_bytes = 1024;
    options.background = true;
    try {
      TraceWriter w(path, syntheticHeader(spec), options);
      emitSyntheticRun(spec, w);
      w.close();
    } catch (const std::runtime_error& e) {
      _exit(std::string(e.what()).find("error writing trace " + path) != std::string::npos ? 0 : 4);
    }
    _exit(5);  // the error went unnoticed
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_FALSE(std::filesystem::exists(path));  // never renamed into place
  bool truncated = false;
  EXPECT_GT(readAll(partialBeside(path), &truncated).size(), 0u);  // what was written reads
  EXPECT_TRUE(truncated);
}

}  // namespace
}  // namespace fdit::trace
