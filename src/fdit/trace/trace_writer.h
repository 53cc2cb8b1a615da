#pragma once

// Streams a run's events into a trace file as the planner reports them. The encoding follows
// the file name: .jsonl (JSON Lines), .jsonl.zst (the same, zstd-compressed), .fdtrace (fdit
// binary), .fdtrace.zst. Records are buffered and handed to the operating system at every
// batch, solution and end record and whenever the buffer passes `flush_bytes`, so a run killed
// with SIGKILL leaves a .partial file that reads up to its last flush. Compressed files end a zstd
// frame at every flush, which is also where a reader can start decompressing. Optionally encoding,
// compression and writing run on the writer's own thread, beside the planner.

#include <cstdint>
#include <memory>
#include <string>

#include "fdit/trace/record_codec.h"
#include "fdit/trace/records/observer.h"

namespace fdit::trace {

enum class TraceDetail : std::uint8_t { kFull, kSummary };
const char* detailName(TraceDetail detail);  // "full", "summary"
// "full" or "summary"; anything else throws UsageError.
TraceDetail parseDetail(const std::string& name);

struct TraceFormat {
  Encoding encoding = Encoding::kJsonLines;
  bool compressed = false;
};
// The format a file name asks for; an unknown extension throws UsageError listing the known.
TraceFormat traceFormatForPath(const std::string& path);

struct TraceWriterOptions {
  TraceDetail detail = TraceDetail::kFull;
  std::size_t flush_bytes = std::size_t(1) << 20;
  // Encode, compress and write on a thread of the writer's own, so the planner only copies
  // each record (into a record the thread has finished with) and hands records over a chunk
  // at a time; records that flush (batch, solution, end) still wait until they are written.
  // The bytes are the same either way. Off by default: on this project's 2-core machine it
  // measured slower than writing inline in CPU and in wall time, even with the second core
  // free (fdit_bench_planner --only tracing; docs/results/tracing.md).
  bool background = false;
  // Random doubles compress little: zstd's first fast level (-1) packs a full 8-D FDIT* trace
  // about twice as fast as level 1 for 3 % more bytes, and unpacks it about three times as
  // fast (`zstd -b`, docs/results/tracing.md).
  int zstd_level = -1;
};

// The longest record a writer wrote, measured as a reader measures it against
// FDIT_MAX_RECORD_BYTES (a JSON line without its newline, a binary frame's body).
struct LargestRecord {
  std::uint64_t bytes = 0;
  std::uint64_t seq = 0;
  EventType type = EventType::kHeader;
};

// The fewest bytes a batch record adding `samples` samples of `dimension` coordinates takes in
// either encoding: what `fdit plan --trace` compares with the record limit before the run.
std::uint64_t batchRecordBytesAtLeast(std::uint64_t samples, std::size_t dimension);

class RecordEncoder;
class EncoderThread;

// The trace is written into a temporary beside its name ("<path>.<random>.partial", never the
// same for two runs) and renamed onto `path` only by close(): a file already there stays as it
// was until the run is complete, and a run that crashes or is killed leaves the readable
// .partial (up to its last flush) instead.
class TraceWriter : public PlannerObserver {
 public:
  // Creates the temporary and writes the header; its `schema` and `detail` are set from this
  // build and `options`. Throws UsageError for an unknown extension or a file that cannot be
  // created, UsageError naming the trace when writing fails later.
  TraceWriter(const std::string& path, Header header, const TraceWriterOptions& options = {});
  // Destroyed normally, it close()s (errors there are dropped: call close() to see them);
  // destroyed while an exception unwinds, it keepPartial()s.
  ~TraceWriter() override;
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  bool wantsCharges() const override { return options_.detail == TraceDetail::kFull; }
  void onBatch(const BatchEvent& e) override;
  void onQuery(const QueryEvent& e) override;
  void onTree(const TreeEvent& e) override;
  void onSolution(const SolutionEvent& e) override;
  void onEnd(const EndEvent& e) override;
  // Any event, numbered like the others (what `fdit trace convert` uses).
  void write(const Event& e);

  // Hands everything buffered to the operating system. Throws on failure.
  void flush();
  // Flushes, closes and renames the temporary onto the trace's name; later events throw.
  // Rethrows a write error (of the encoder thread too); the temporary then stays.
  void close();
  // Flushes and closes but leaves the trace under its temporary name, which it returns.
  const std::string& keepPartial();
  // Closes and removes the temporary (unless close() already renamed it).
  void discard();

  const std::string& path() const { return path_; }
  const std::string& partialPath() const { return partial_; }
  const Header& header() const { return header_; }
  std::uint64_t events() const { return seq_; }
  // After close(), keepPartial() or discard(): the longest event record written.
  const LargestRecord& largestRecord() const { return largest_; }

 private:
  enum class State { kOpen, kCommitted, kKept, kDiscarded };

  template <class E>
  void add(const E& e, bool flush_now);
  void finish();  // drains the thread, flushes and closes the file

  std::string path_;
  Header header_;
  TraceWriterOptions options_;
  TraceFormat format_;
  std::string partial_;
  int exceptions_at_start_;
  State state_ = State::kOpen;
  std::unique_ptr<RecordEncoder> encoder_;
  std::unique_ptr<EncoderThread> worker_;  // set when options.background
  std::uint64_t seq_ = 0;
  LargestRecord largest_;
};

}  // namespace fdit::trace
