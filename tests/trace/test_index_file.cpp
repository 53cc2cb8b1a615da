// TRACE.fdidx: an index kept beside its trace is used only while it fits the trace; a stale,
// damaged or unwritable one costs a rebuild, never a wrong answer; and the state a replay
// from the index rebuilds equals the state a front-to-back replay builds, at any record.

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <sstream>

#include "fdit/common/input_error.h"
#include "fdit/common/rng.h"
#include "fdit/trace/binary_codec.h"
#include "fdit/trace/index_file.h"
#include "fdit/trace/replay.h"
#include "fdit/trace/replay_checkpoints.h"
#include "fdit/trace/trace_index.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

namespace fs = std::filesystem;

// An index is written only for a trace that has settled (index_file.h): tests age theirs.
void age(const std::string& path, int seconds = 60) {
  fs::last_write_time(path, fs::file_time_type::clock::now() - std::chrono::seconds(seconds));
}

// Everything a replay state holds, as text: equal text, equal states.
std::string stateText(const ReplayState& s) {
  std::ostringstream o;
  o.precision(17);
  o << "batch " << s.batch() << " iteration " << s.iteration() << " records " << s.records()
    << " queries " << s.queries() << " last " << (s.lastQuery() ? *s.lastQuery() : 0) << "/"
    << s.lastQuery().has_value() << " wall " << s.wallTime() << " alive " << s.aliveCount()
    << " tree " << s.treeSize() << " solutions " << s.solutions().size() << " best "
    << (s.best() ? s.best()->cost : -1) << " end " << s.end().has_value() << "\n";
  for (const SampleState& x : s.samples()) {
    o << x.id << " " << x.valid << x.alive << x.in_tree << " " << x.batch_added << " "
      << x.batch_pruned << " " << x.parent << " " << x.edge_cost << " " << x.cost_to_come;
    for (double v : s.point(x)) o << " " << v;
    o << "\n";
  }
  for (const auto& [a, b] : s.invalidEdges()) o << "invalid " << a << " " << b << "\n";
  return o.str();
}

// The state before record `seq`, replayed from the start of the trace as readers always did.
std::string sequentialState(const std::string& path, std::uint64_t seq) {
  TraceReader reader(path);
  ReplayState state;
  replayUntil(reader, state, [seq](const RecordKey& k) { return k.seq >= seq; });
  return stateText(state);
}

// Every query and the end state, through the index: what an open must answer the same.
std::string answers(IndexedTrace& t) {
  std::ostringstream o;
  const TraceIndex& ix = t.index();
  o << ix.records() << " " << ix.queries() << " " << ix.batches() << " " << ix.truncated() << " "
    << ix.truncatedAt() << "\n";
  for (std::uint64_t q : ix.queryNumbers()) {
    Record r{ix.query(q)->seq, t.readQuery(q)};
    o << canonical(r);
  }
  ReplayCheckpoints checkpoints(ix, t.reader().path());
  o << stateText(checkpoints.before(ix.records()));
  return o.str();
}

class IndexFile : public TraceTest, public ::testing::WithParamInterface<std::string> {
 protected:
  std::string writeAged(const SyntheticRunSpec& spec) {
    TraceWriterOptions options;
    options.flush_bytes = 2048;  // compressed: many frames
    writeSynthetic("t" + GetParam(), spec, options);
    const std::string path = file("t" + GetParam());
    age(path);
    return path;
  }
  static SyntheticRunSpec spec(std::uint64_t seed = 1) {
    SyntheticRunSpec s = smallSpec();
    s.batches = 6;
    s.queries_per_batch = 12;
    s.seed = seed;
    return s;
  }
};

TEST_P(IndexFile, IsWrittenOnceAndReadBackWithTheSameAnswers) {
  const std::string path = writeAged(spec());
  std::string built;
  {
    IndexedTrace t(path);
    EXPECT_FALSE(t.indexFromFile());
    built = answers(t);
  }
  ASSERT_TRUE(fs::exists(indexPathFor(path)));
  IndexedTrace again(path);
  EXPECT_TRUE(again.indexFromFile());
  EXPECT_EQ(answers(again), built);
  // The file holds every field: written from what it read, it is the same bytes.
  const auto fp = fingerprintOf(path);
  ASSERT_TRUE(fp);
  const std::string bytes = slurp(indexPathFor(path));
  const auto decoded = decodeIndex(bytes, *fp);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(encodeIndex(*decoded, *fp), bytes);
}

TEST_P(IndexFile, AYoungTraceIsIndexedInMemoryOnly) {
  writeSynthetic("t" + GetParam(), spec());
  const std::string path = file("t" + GetParam());
  IndexedTrace t(path);
  EXPECT_FALSE(t.indexFromFile());
  EXPECT_FALSE(fs::exists(indexPathFor(path)));
  IndexedTrace memory(path, IndexCache::kMemory);
  age(path);
  IndexedTrace still(path, IndexCache::kMemory);
  EXPECT_FALSE(fs::exists(indexPathFor(path)));
}

TEST_P(IndexFile, ATraceRewrittenUnderItsNameIsIndexedAgain) {
  const std::string path = writeAged(spec(1));
  const auto when = fs::last_write_time(path);
  { IndexedTrace t(path); }
  ASSERT_TRUE(fs::exists(indexPathFor(path)));
  // Other content, the same name and the same modification time: the size or the bytes at
  // either end tell it apart.
  auto other = spec(2);
  other.queries_per_batch = 13;
  writeAged(other);
  fs::last_write_time(path, when);
  IndexedTrace fresh(path, IndexCache::kMemory);
  IndexedTrace t(path);
  EXPECT_FALSE(t.indexFromFile());
  EXPECT_EQ(answers(t), answers(fresh));
  EXPECT_EQ(t.index().queries(), 6u * 13u);
  // It replaced the stale index.
  IndexedTrace again(path);
  EXPECT_TRUE(again.indexFromFile());
}

TEST_P(IndexFile, ADamagedIndexIsRebuiltWithTheSameAnswers) {
  const std::string path = writeAged(spec());
  std::string expected;
  {
    IndexedTrace t(path);
    expected = answers(t);
  }
  const std::string good = slurp(indexPathFor(path));
  std::vector<std::string> damaged = {"",
                                      "x",
                                      good.substr(0, 7),
                                      good.substr(0, good.size() / 2),
                                      good + "tail",
                                      std::string(good.size(), '\0')};
  fdit::StableRng rng(5);
  for (int i = 0; i < 40; ++i) {  // one flipped byte anywhere: magic, format, fingerprint, body
    std::string b = good;
    b[rng.next() % b.size()] ^= static_cast<char>(1 + rng.next() % 255);
    damaged.push_back(b);
  }
  for (std::size_t i = 0; i < damaged.size(); ++i) {
    spit(indexPathFor(path), damaged[i]);
    IndexedTrace t(path);
    EXPECT_FALSE(t.indexFromFile()) << "damage " << i;
    EXPECT_EQ(answers(t), expected) << "damage " << i;
    EXPECT_EQ(slurp(indexPathFor(path)), good) << "damage " << i << ": rewritten";
  }
}

TEST_P(IndexFile, ACutTraceOpensUpToItsLastWholeRecord) {
  const std::string path = writeAged(spec());
  const auto all = readAll(path);
  { IndexedTrace t(path); }
  const std::string bytes = slurp(path);
  spit(path, bytes.substr(0, bytes.size() * 3 / 5));  // a killed run
  bool truncated = false;
  const auto part = readAll(path, &truncated);
  ASSERT_TRUE(truncated);
  IndexedTrace t(path);  // the old index is stale now
  EXPECT_FALSE(t.indexFromFile());
  EXPECT_TRUE(t.index().truncated());
  EXPECT_EQ(t.index().records(), part.size());
  age(path);
  { IndexedTrace kept(path); }
  IndexedTrace again(path);
  ASSERT_TRUE(again.indexFromFile());
  EXPECT_TRUE(again.index().truncated());
  EXPECT_EQ(again.index().records(), part.size());
  for (std::size_t s = 0; s < part.size(); ++s) {
    EXPECT_EQ(canonical(again.readSeq(s)), canonical(all[s]));
  }
  ReplayCheckpoints checkpoints(again.index(), path);
  EXPECT_EQ(stateText(checkpoints.before(part.size())), sequentialState(path, part.size()));
}

TEST_P(IndexFile, AnIndexThatCannotBeWrittenStaysInMemory) {
  const std::string path = writeAged(spec());
  fs::create_directory(indexPathFor(path));  // in the way of the file
  IndexedTrace t(path);
  EXPECT_FALSE(t.indexFromFile());
  EXPECT_EQ(t.index().queries(), 72u);
  EXPECT_TRUE(fs::is_directory(indexPathFor(path)));
  EXPECT_EQ(entries(), 2u);  // no temporary file left behind
}

TEST_P(IndexFile, AReadOnlyFolderIsReadWithoutAnIndexFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into a read-only folder";
  const std::string path = writeAged(spec());
  fs::permissions(dir_, fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                  fs::perm_options::remove);
  IndexedTrace t(path);
  EXPECT_FALSE(t.indexFromFile());
  EXPECT_EQ(t.index().queries(), 72u);
  EXPECT_FALSE(fs::exists(indexPathFor(path)));
  fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
}

TEST_P(IndexFile, AWrongIndexWithARightChecksumIsRefusedOrReadCleanly) {
  // What a forged (or miscomputed) index file can do: every table entry is checked before use
  // and every record read through it is checked as read, so the worst is a clean refusal.
  const std::string path = writeAged(spec());
  { IndexedTrace t(path); }
  const std::string good = slurp(indexPathFor(path));
  constexpr std::size_t kPreamble = 48;  // magic, format, fingerprint, body length and CRC
  ASSERT_GT(good.size(), kPreamble);
  fdit::StableRng rng(17);
  int used = 0;
  for (int i = 0; i < 150; ++i) {
    std::string body = good.substr(kPreamble);
    for (int flips = 1 + static_cast<int>(rng.next() % 4); flips > 0; --flips) {
      body[rng.next() % body.size()] ^= static_cast<char>(1 + rng.next() % 255);
    }
    std::string file = good.substr(0, kPreamble - 4);
    const std::uint32_t crc = frameChecksum(body);
    for (int b = 0; b < 4; ++b) file.push_back(static_cast<char>(crc >> (8 * b)));
    spit(indexPathFor(path), file + body);
    try {
      IndexedTrace t(path);
      used += t.indexFromFile();
      ReplayCheckpoints checkpoints(t.index(), path);
      checkpoints.before(t.index().records());
      for (std::uint64_t q : t.index().queryNumbers()) t.readQuery(q);
      for (std::uint32_t b : t.index().batchNumbers()) t.seekBatch(b);
      if (t.index().records() > 0) t.readSeq(t.index().records() - 1);
    } catch (const InputError&) {
    } catch (const std::out_of_range&) {
    }
  }
  EXPECT_GT(used, 0);  // some changes leave a table that passes its checks
}

// The index file `good` with its body changed by `change` and its CRC made right again.
std::string forge(const std::string& good, const std::function<void(std::string&)>& change) {
  constexpr std::size_t kPreamble = 48;
  std::string body = good.substr(kPreamble);
  change(body);
  std::string file = good.substr(0, kPreamble - 4);
  const std::uint32_t crc = frameChecksum(body);
  for (int b = 0; b < 4; ++b) file.push_back(static_cast<char>(crc >> (8 * b)));
  return file + body;
}

std::string littleEndian(std::uint64_t v, int bytes) {
  std::string s;
  for (int b = 0; b < bytes; ++b) s.push_back(static_cast<char>(v >> (8 * b)));
  return s;
}

TEST_P(IndexFile, AForgedBatchTableCannotStartABatchAtAnothersRecord) {
  // fuzz_index's first finding (regressions/index/batch-renumbered-in-a-forged-table): the last
  // batch's entry renamed to a batch the trace does not have passes every table check, and
  // seekBatch went to its record as the start of that batch.
  const std::string path = writeAged(spec());
  { IndexedTrace t(path); }
  const std::string good = slurp(indexPathFor(path));
  std::uint32_t forged_batch = 0;
  {
    IndexedTrace t(path);
    const auto& e = t.index().batchEntries().back();
    const std::string entry =
        littleEndian(e.batch, 4) + littleEndian(e.seq, 8) + littleEndian(e.offset, 8);
    forged_batch = e.batch + 1000;
    spit(indexPathFor(path), forge(good, [&](std::string& body) {
           const std::size_t at = body.find(entry);
           ASSERT_NE(at, std::string::npos);
           body.replace(at, 4, littleEndian(forged_batch, 4));
         }));
  }
  IndexedTrace t(path);
  ASSERT_TRUE(t.indexFromFile());  // its tables pass their checks
  ASSERT_EQ(t.index().batchNumbers().back(), forged_batch);
  EXPECT_THROW(t.seekBatch(forged_batch), InputError);
  EXPECT_NO_THROW(t.seekBatch(t.index().batchNumbers().front()));
  Record r;
  ASSERT_TRUE(t.reader().next(r));  // the seek goes back to the record it checked
  EXPECT_EQ(r.seq, t.index().batchEntries().front().seq);
}

TEST_P(IndexFile, TheStateBeforeAnyRecordIsTheSequentialReplays) {
  auto s = spec(3);
  s.batches = 8;
  const std::string path = writeAged(s);
  { IndexedTrace t(path); }
  IndexedTrace t(path);
  ASSERT_TRUE(t.indexFromFile());
  const std::uint64_t n = t.index().records();
  ReplayCheckpoints checkpoints(t.index(), path);
  // Random records in a random order, so that replays start from checkpoints behind and
  // ahead of them; and both ends.
  fdit::StableRng rng(11);
  std::vector<std::uint64_t> seqs = {n, 0, n - 1, 1};
  for (int i = 0; i < 60; ++i) seqs.push_back(rng.next() % (n + 1));
  for (std::uint64_t seq : seqs) {
    EXPECT_EQ(stateText(checkpoints.before(seq)), sequentialState(path, seq)) << "seq " << seq;
  }
  EXPECT_GT(checkpoints.checkpoints(), 1u);
  EXPECT_LE(checkpoints.checkpoints(), t.index().batches());  // at batch starts only
  EXPECT_THROW(checkpoints.before(n + 1), std::out_of_range);
}

TEST_P(IndexFile, WarmingAheadKeepsSpacedStatesAndChangesNoAnswer) {
  auto s = spec(5);
  s.batches = 20;
  const std::string path = writeAged(s);
  { IndexedTrace t(path); }
  IndexedTrace t(path);
  const std::uint64_t n = t.index().records();
  ReplayCheckpoints checkpoints(t.index(), path);
  EXPECT_FALSE(checkpoints.warmed());
  int calls = 0;
  while (checkpoints.warm(std::chrono::microseconds(50))) ++calls;
  EXPECT_TRUE(checkpoints.warmed());
  EXPECT_FALSE(checkpoints.warm(std::chrono::seconds(1)));  // nothing left to do
  // A sixteenth of the log apart: more than a few, fewer than one a batch.
  EXPECT_GE(checkpoints.checkpoints(), 5u) << "after " << calls << " calls";
  EXPECT_LE(checkpoints.checkpoints(), ReplayCheckpoints::kSpread + 2);
  fdit::StableRng rng(13);
  std::vector<std::uint64_t> seqs = {n, 0, n - 1};
  for (int i = 0; i < 30; ++i) seqs.push_back(rng.next() % (n + 1));
  for (std::uint64_t seq : seqs) {
    EXPECT_EQ(stateText(checkpoints.before(seq)), sequentialState(path, seq)) << "seq " << seq;
  }
}

TEST_P(IndexFile, ScrubbingThroughEveryBatchKeepsABoundedNumberOfStates) {
  auto s = spec(9);
  s.batches = 40;
  const std::string path = writeAged(s);
  IndexedTrace t(path);
  ReplayCheckpoints checkpoints(t.index(), path);
  const auto& batches = t.index().batchEntries();
  for (const auto& b : batches) checkpoints.before(b.seq + 1);
  EXPECT_LE(checkpoints.checkpoints(), ReplayCheckpoints::kSpread + ReplayCheckpoints::kNear + 2);
  fdit::StableRng rng(3);
  for (int i = 0; i < 10; ++i) {
    const std::uint64_t seq = batches[rng.next() % batches.size()].seq + 1;
    EXPECT_EQ(stateText(checkpoints.before(seq)), sequentialState(path, seq)) << "seq " << seq;
  }
}

TEST_P(IndexFile, AStateCopiedIntoAnotherIsTheSameAsANewOne) {
  const std::string path = writeAged(spec(7));
  IndexedTrace t(path);
  const std::uint64_t n = t.index().records();
  ReplayCheckpoints checkpoints(t.index(), path);
  ReplayState reused;
  // From a later state to an earlier one and back: the reused arrays hold no leftovers.
  for (std::uint64_t seq : {n, n / 3, std::uint64_t{0}, n / 2, n}) {
    checkpoints.before(seq, reused);
    EXPECT_EQ(stateText(reused), sequentialState(path, seq)) << "seq " << seq;
  }
}

// A viewer hands each moment's state back once it has drawn it (TraceFrames): a jump after
// warming, then stepping on query by query and scrubbing every batch, keeps a bounded set of
// checkpoints, answers as a sequential replay does, and the next moment after one handed back
// replays from it (so it replays only the records in between).
TEST_P(IndexFile, MomentsHandedBackAreCheckpointsAndStayBounded) {
  auto s = spec(6);
  s.batches = 40;
  const std::string path = writeAged(s);
  IndexedTrace t(path);
  const std::uint64_t n = t.index().records();
  ReplayCheckpoints checkpoints(t.index(), path);
  while (checkpoints.warm(std::chrono::seconds(1))) {
  }
  const std::size_t warmed = checkpoints.checkpoints();
  ReplayState end = checkpoints.before(n - 1);
  EXPECT_EQ(stateText(end), sequentialState(path, n - 1));
  checkpoints.keepMoment(std::move(end));
  EXPECT_EQ(checkpoints.checkpoints(), warmed + 1);  // the first visit kept no copy beside it
  ReplayState next = checkpoints.before(n);          // from the moment handed back: one record on
  EXPECT_EQ(stateText(next), sequentialState(path, n));
  ReplayState unrelated = checkpoints.before(n / 2);
  checkpoints.keepMoment(std::move(next));  // not the last before()'s state: ignored
  EXPECT_EQ(checkpoints.checkpoints(), warmed + 1);
  checkpoints.keepMoment(std::move(unrelated));
  EXPECT_EQ(checkpoints.checkpoints(), warmed + 2);
  for (const auto& b : t.index().batchEntries()) {
    ReplayState at = checkpoints.before(b.seq + 1);
    checkpoints.keepMoment(std::move(at));
    EXPECT_LE(checkpoints.checkpoints(), warmed + ReplayCheckpoints::kNear);
  }
  fdit::StableRng rng(5);
  for (int i = 0; i < 20; ++i) {
    const std::uint64_t seq = rng.next() % (n + 1);
    ReplayState at = checkpoints.before(seq);
    EXPECT_EQ(stateText(at), sequentialState(path, seq)) << "seq " << seq;
    checkpoints.keepMoment(std::move(at));
  }
  EXPECT_LE(checkpoints.checkpoints(), warmed + ReplayCheckpoints::kNear + 1);
  // Kept for Keep::kNone: nothing.
  ReplayCheckpoints none(t.index(), path, ReplayCheckpoints::Keep::kNone);
  none.keepMoment(none.before(n));
  EXPECT_EQ(none.checkpoints(), 1u);
}

// A caller that asks for one moment keeps no checkpoint, and gets the same state.
TEST_P(IndexFile, AReplayThatKeepsNothingBuildsTheSameState) {
  const std::string path = writeAged(spec(4));
  IndexedTrace t(path);
  const std::uint64_t n = t.index().records();
  for (std::uint64_t seq : {n, n / 2, std::uint64_t{0}, n - 1}) {
    ReplayCheckpoints none(t.index(), path, ReplayCheckpoints::Keep::kNone);
    EXPECT_EQ(stateText(none.before(seq)), sequentialState(path, seq)) << "seq " << seq;
    EXPECT_EQ(stateText(none.before(seq)), sequentialState(path, seq)) << "again, seq " << seq;
    EXPECT_EQ(none.checkpoints(), 1u);  // the start only
  }
}

// An index read from its file uses the log where the file's bytes lie; the log stays whole
// in a copy of the index after the trace that read it is gone.
TEST_P(IndexFile, ALoadedIndexKeepsTheBuiltReplayLog) {
  const std::string path = writeAged(spec(5));
  std::string built;
  {
    IndexedTrace t(path);
    ASSERT_FALSE(t.indexFromFile());
    built = std::string(t.index().replayLog());
  }
  ASSERT_FALSE(built.empty());
  std::optional<TraceIndex> copy;
  {
    IndexedTrace t(path);
    ASSERT_TRUE(t.indexFromFile());
    copy = t.index();
  }
  EXPECT_EQ(std::string(copy->replayLog()), built);
  ReplayCheckpoints checkpoints(*copy, path);
  EXPECT_EQ(stateText(checkpoints.before(copy->records())), sequentialState(path, copy->records()));
}

INSTANTIATE_TEST_SUITE_P(Encodings, IndexFile, ::testing::ValuesIn(allExtensions()), extensionName);

}  // namespace
}  // namespace fdit::trace
