#pragma once

// Random access into a trace: one streaming scan records where every 32nd record, every query
// and every batch begins, and which zstd frames exist; IndexedTrace then jumps to query N, the
// first record of batch B or record S and decodes just that. The scan decodes and checks every
// record as `fdit trace validate` does (decodeChecked), so whatever reads a trace through an
// index refuses what validate refuses. The index costs 24 bytes a query and batch plus 8 bytes
// every 32 records, whatever the file's size; reading never holds more than one record and a 64 KiB
// buffer.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdit/trace/trace_reader.h"

namespace fdit::trace {

class TraceIndex {
 public:
  static constexpr std::uint64_t kStride = 32;  // records between two checkpoints

  // Scans `reader` from where it stands (just after the header) to its end.
  static TraceIndex build(TraceReader& reader);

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

 private:
  struct Entry {
    std::uint64_t key;  // query or batch number
    std::uint64_t seq;
    std::uint64_t offset;
  };
  RecordLocation locate(std::uint64_t seq, std::uint64_t offset) const;
  static std::optional<RecordLocation> find(const TraceIndex& index,
                                            const std::vector<Entry>& entries, std::uint64_t key);

  bool compressed_ = false;
  std::vector<RestartPoint> frames_;
  std::vector<std::uint64_t> checkpoints_;  // offset of record seq = i * kStride
  std::vector<Entry> queries_;
  std::vector<Entry> batches_;
  std::vector<std::uint64_t> solutions_;
  std::array<std::uint64_t, kEventTypeCount> counts_{};
  std::uint64_t records_ = 0;
  bool truncated_ = false;
  std::uint64_t truncated_at_ = 0;
};

// A trace opened for random access: the reader plus its index.
class IndexedTrace {
 public:
  explicit IndexedTrace(const std::string& path);

  const Header& header() const { return reader_.header(); }
  const TraceIndex& index() const { return index_; }
  TraceReader& reader() { return reader_; }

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
  TraceIndex index_;
};

}  // namespace fdit::trace
