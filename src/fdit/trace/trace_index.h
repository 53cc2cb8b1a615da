#pragma once

// Random access into a trace: one streaming scan records where every 32nd record, every query
// and every batch begins, and which zstd frames exist; IndexedTrace then jumps to query N, the
// first record of batch B or record S and decodes just that. The scan decodes and checks every
// record as `fdit trace validate` does (decodeChecked), so an index exists only for records
// validate accepts. It also keeps the replay log: every record that is not a query, re-encoded
// in the binary encoding (a few percent of a full trace), so the state of the run before any
// record (ReplayCheckpoints) is rebuilt without decompressing the queries in between.
//
// IndexedTrace keeps the index beside the trace, in TRACE.fdidx (index_file.h), and trusts it
// on a later open only when the trace's fingerprint still matches; otherwise it scans again.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fdit/trace/trace_reader.h"

namespace fdit::trace {

class TraceIndex {
 public:
  static constexpr std::uint64_t kStride = 32;  // records between two checkpoints

  // A query record's place, the key fields a replay needs when it skips the query, and what
  // `fdit render --pick` scores it by (viz/replay/query_pick.h), so a pick reads no query.
  struct QueryEntry {
    std::uint64_t query = 0;
    std::uint64_t seq = 0;
    std::uint64_t offset = 0;
    std::uint64_t iteration = 0;
    std::uint32_t batch = 0;
    std::uint32_t steps = 0;  // refinement steps
    double phi_drop = 0;      // Phi at the first step minus at the chosen one (0: < 2 steps)
  };
  // Where a batch's first record is.
  struct BatchEntry {
    std::uint32_t batch = 0;
    std::uint64_t seq = 0;
    std::uint64_t offset = 0;
  };
  // A record with a wall-clock time (batch, solution, end): what "at time t" is found by.
  struct TimedEntry {
    std::uint64_t seq = 0;
    double wall_time = 0;
  };

  // Scans `reader` from where it stands (just after the header) to its end, decoding and
  // replaying every record. Without `keep_log` the replay log stays empty (validate's use).
  static TraceIndex build(TraceReader& reader, bool keep_log = true);

  std::uint64_t records() const { return records_; }
  std::uint64_t count(EventType type) const { return counts_[static_cast<int>(type)]; }
  std::uint64_t queries() const { return queries_.size(); }
  std::uint64_t batches() const { return batches_.size(); }
  bool truncated() const { return truncated_; }
  std::uint64_t truncatedAt() const { return truncated_at_; }
  std::uint64_t frames() const { return frames_.size(); }

  // Locations; nullopt when the trace has no such record.
  std::optional<RecordLocation> seq(std::uint64_t seq) const;  // checkpoint at or before it
  std::optional<RecordLocation> query(std::uint64_t query) const;
  std::optional<RecordLocation> batch(std::uint32_t batch) const;  // its first record
  // The query numbers in file order (usually 0, 1, 2, ...).
  std::vector<std::uint64_t> queryNumbers() const;
  // Batch numbers present, in order.
  std::vector<std::uint32_t> batchNumbers() const;
  const std::vector<std::uint64_t>& solutionSeqs() const { return solutions_; }

  const std::vector<QueryEntry>& queryEntries() const { return queries_; }
  const std::vector<BatchEntry>& batchEntries() const { return batches_; }
  const std::vector<TimedEntry>& timedEntries() const { return timed_; }
  // Every record that is not a query, in order, as binary frames (binary_codec.h); empty when
  // built without it. Copies of an index share it.
  std::string_view replayLog() const { return log_; }
  bool hasReplayLog() const { return has_log_; }

 private:
  friend struct IndexTables;  // index_file.cpp writes and reads every field

  RecordLocation locate(std::uint64_t seq, std::uint64_t offset) const;

  bool compressed_ = false;
  std::vector<RestartPoint> frames_;
  std::vector<std::uint64_t> checkpoints_;  // offset of record seq = i * kStride
  std::vector<QueryEntry> queries_;
  std::vector<BatchEntry> batches_;
  std::vector<TimedEntry> timed_;
  std::vector<std::uint64_t> solutions_;
  std::array<std::uint64_t, kEventTypeCount> counts_{};
  std::uint64_t records_ = 0;
  bool truncated_ = false;
  std::uint64_t truncated_at_ = 0;
  bool has_log_ = false;
  // The log's bytes and what keeps them: the string a scan built, or the whole .fdidx file as
  // it was read (index_file.cpp), whose tail the log is, so a loaded index copies no log.
  std::shared_ptr<const void> log_owner_;
  std::string_view log_;
};

// Where IndexedTrace keeps the index it builds.
enum class IndexCache {
  kBesideTrace,  // read TRACE.fdidx if it fits the trace, else build and try to write it
  kMemory,       // build it, keep it in memory only
};

// A trace opened for random access: the reader plus its index.
class IndexedTrace {
 public:
  explicit IndexedTrace(const std::string& path, IndexCache cache = IndexCache::kBesideTrace);

  const Header& header() const { return reader_.header(); }
  const TraceIndex& index() const { return index_; }
  TraceReader& reader() { return reader_; }
  // Whether the index was read from TRACE.fdidx (rather than built by scanning the trace).
  bool indexFromFile() const { return from_file_; }

  // Throw std::out_of_range when the trace has no such record (InputError if the file no
  // longer matches its index).
  Record readSeq(std::uint64_t seq);
  QueryEvent readQuery(std::uint64_t query);
  RefinementStep readStep(std::uint64_t query, std::size_t step);
  // Positions the reader so its next() returns record `seq` and then those after it.
  void seekSeq(std::uint64_t seq);
  void seekBatch(std::uint32_t batch);

 private:
  [[noreturn]] void changed() const;

  TraceReader reader_;
  bool from_file_ = false;
  TraceIndex index_;
};

}  // namespace fdit::trace
