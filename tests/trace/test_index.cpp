// Random access through the index returns exactly what a front-to-back read returns.

#include "fdit/trace/trace_index.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

class Index : public TraceTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(Index, RandomAccessEqualsSequentialRead) {
  auto spec = smallSpec();
  spec.batches = 5;
  spec.queries_per_batch = 30;
  TraceWriterOptions options;
  options.flush_bytes = 4096;  // compressed: many frames to start from
  const std::string path = file("t" + GetParam());
  writeSynthetic("t" + GetParam(), spec, options);
  const std::vector<Record> all = readAll(path);

  IndexedTrace trace(path);
  const TraceIndex& ix = trace.index();
  EXPECT_EQ(ix.records(), all.size());
  EXPECT_FALSE(ix.truncated());
  EXPECT_EQ(ix.count(EventType::kQuery), 150u);
  EXPECT_EQ(ix.count(EventType::kBatch), 5u);
  EXPECT_EQ(ix.count(EventType::kEnd), 1u);
  EXPECT_EQ(ix.solutionSeqs().size(), 4u);
  if (GetParam().find(".zst") != std::string::npos) {
    EXPECT_GT(ix.frames(), 5u);
  }

  // Records in a scrambled order, so every jump goes somewhere new.
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::uint64_t s = (i * 7919) % all.size();
    EXPECT_EQ(canonical(trace.readSeq(s)), canonical(all[s])) << "seq " << s;
  }
  for (const auto& r : all) {
    if (const auto* q = std::get_if<QueryEvent>(&r.event)) {
      const QueryEvent got = trace.readQuery(q->query);
      EXPECT_EQ(canonical({r.seq, got}), canonical(r));
      EXPECT_EQ(trace.readStep(q->query, 1).phi, q->steps[1].phi);
    }
  }
  // The first record of each batch is its batch record, and reading on from there continues.
  for (std::uint32_t b : ix.batchNumbers()) {
    trace.seekBatch(b);
    Record r;
    ASSERT_TRUE(trace.reader().next(r));
    EXPECT_EQ(std::get<BatchEvent>(r.event).batch, b);
    ASSERT_TRUE(trace.reader().next(r));
    EXPECT_EQ(canonical(r), canonical(all[r.seq]));
  }
  EXPECT_THROW(trace.readQuery(150), std::out_of_range);
  EXPECT_THROW(trace.readSeq(all.size()), std::out_of_range);
  EXPECT_THROW(trace.readStep(0, 2), std::out_of_range);
}

TEST_P(Index, ATruncatedTraceIndexesItsWholeRecords) {
  const std::string path = file("t" + GetParam());
  TraceWriterOptions options;
  options.flush_bytes = 1024;
  writeSynthetic("t" + GetParam(), smallSpec(), options);
  const auto all = readAll(path);
  std::string bytes = slurp(path);
  spit(path, bytes.substr(0, bytes.size() * 2 / 3));
  bool truncated = false;
  const auto part = readAll(path, &truncated);
  ASSERT_TRUE(truncated);
  IndexedTrace trace(path);
  EXPECT_TRUE(trace.index().truncated());
  EXPECT_EQ(trace.index().records(), part.size());
  for (std::size_t s = 0; s < part.size(); ++s) {
    EXPECT_EQ(canonical(trace.readSeq(s)), canonical(all[s]));
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, Index, ::testing::ValuesIn(allExtensions()), extensionName);

}  // namespace
}  // namespace fdit::trace
