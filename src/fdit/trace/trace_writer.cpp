#include "fdit/trace/trace_writer.h"

#include <zstd.h>

#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"
#include "fdit/trace/binary_codec.h"
#include "fdit/trace/json_codec.h"

namespace fdit::trace {

// Where encoded bytes go: the file, compressed or not. Each write() reaches the operating
// system before it returns (no stdio buffering left behind), so SIGKILL loses nothing written.
class TraceSink {
 public:
  // Writes into `temporary`; `path` (the trace's final name) is what messages name.
  TraceSink(const std::string& path, const std::string& temporary, const TraceFormat& format,
            int level)
      : path_(path) {
    file_ = std::fopen(temporary.c_str(), "wb");
    if (!file_) {
      throw UsageError("cannot write trace " + path + ": " + std::strerror(errno));
    }
    if (format.compressed) {
      cctx_ = ZSTD_createCCtx();
      if (!cctx_) throw std::bad_alloc();
      ZSTD_CCtx_setParameter(cctx_, ZSTD_c_compressionLevel, level);
      ZSTD_CCtx_setParameter(cctx_, ZSTD_c_checksumFlag, 1);
    }
  }
  ~TraceSink() {
    if (file_) std::fclose(file_);
    ZSTD_freeCCtx(cctx_);
  }

  // Writes `bytes` (compressed: as one whole zstd frame) and flushes the stdio buffer.
  void write(const std::string& bytes) {
    if (!file_) throw std::runtime_error("trace " + path_ + " is already closed");
    const char* data = bytes.data();
    std::size_t size = bytes.size();
    if (cctx_) {
      compressed_.resize(ZSTD_compressBound(bytes.size()));
      const std::size_t n =
          ZSTD_compress2(cctx_, compressed_.data(), compressed_.size(), data, size);
      if (ZSTD_isError(n)) {
        throw std::runtime_error("zstd failed on trace " + path_ + ": " + ZSTD_getErrorName(n));
      }
      data = compressed_.data();
      size = n;
    }
    if (std::fwrite(data, 1, size, file_) != size || std::fflush(file_) != 0) {
      throw UsageError("error writing trace " + path_ + ": " + std::strerror(errno));
    }
  }

  void close() {
    if (!file_) return;
    const int r = std::fclose(file_);
    file_ = nullptr;
    if (r != 0) throw UsageError("error closing trace " + path_ + ": " + std::strerror(errno));
  }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  ZSTD_CCtx* cctx_ = nullptr;
  std::vector<char> compressed_;
};

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

const char* detailName(TraceDetail detail) {
  return detail == TraceDetail::kFull ? "full" : "summary";
}

TraceDetail parseDetail(const std::string& name) {
  if (name == "full") return TraceDetail::kFull;
  if (name == "summary") return TraceDetail::kSummary;
  throw UsageError("trace detail '" + name + "' is unknown; expected full or summary");
}

TraceFormat traceFormatForPath(const std::string& path) {
  if (endsWith(path, ".jsonl")) return {Encoding::kJsonLines, false};
  if (endsWith(path, ".jsonl.zst")) return {Encoding::kJsonLines, true};
  if (endsWith(path, ".fdtrace")) return {Encoding::kBinary, false};
  if (endsWith(path, ".fdtrace.zst")) return {Encoding::kBinary, true};
  throw UsageError("trace file '" + path +
                   "' has an unknown extension; expected .jsonl, .jsonl.zst, .fdtrace or "
                   ".fdtrace.zst");
}

// Encodes records into a buffer and hands it to the sink at every flush: at the records that
// ask for one and whenever the buffer passes flush_bytes. Used by one thread at a time.
class RecordEncoder {
 public:
  RecordEncoder(const std::string& path, const std::string& temporary, const TraceFormat& format,
                const TraceWriterOptions& options, const Header& header)
      : format_(format),
        flush_bytes_(options.flush_bytes),
        encode_{options.detail == TraceDetail::kFull},
        sink_(path, temporary, format, options.zstd_level) {
    if (format_.encoding == Encoding::kJsonLines) {
      appendJson(buffer_, header);
    } else {
      buffer_.append(kBinaryMagic);
      appendBinary(buffer_, header);
    }
    flush();
  }

  template <class E>
  void add(std::uint64_t seq, const E& e, bool flush_now) {
    const std::size_t before = buffer_.size();
    if (format_.encoding == Encoding::kJsonLines) {
      appendJson(buffer_, seq, e, encode_);
    } else {
      appendBinary(buffer_, seq, e, encode_);
    }
    // What a reader measures against its record limit: the line without its newline, or the
    // frame's body.
    const std::size_t record =
        buffer_.size() - before - (format_.encoding == Encoding::kJsonLines ? 1 : kFrameHeaderSize);
    if (record > largest_.bytes) largest_ = {record, seq, eventTypeOf<E>()};
    if (flush_now || buffer_.size() >= flush_bytes_) flush();
  }

  const LargestRecord& largest() const { return largest_; }

  void flush() {
    if (buffer_.empty()) return;
    sink_.write(buffer_);
    buffer_.clear();
  }

  void close() {
    flush();
    sink_.close();
  }

 private:
  TraceFormat format_;
  std::size_t flush_bytes_;
  EncodeOptions encode_;
  TraceSink sink_;
  std::string buffer_;
  LargestRecord largest_;
};

// Runs a RecordEncoder on its own thread: the planner's thread only copies each record into a
// chunk, and hands the thread a whole chunk at a time (one lock and one wake-up for hundreds
// of records; a hand-off per record cost more than encoding it). The copies go into records
// the thread has encoded before, so once warm they allocate nothing. A record that asks for a
// flush is handed over at once and waits until it is written, so "after onBatch returns, the
// batch is in the file" holds as without the thread, and the frames and bytes are the same
// (flush decisions depend on the records alone). A write error is rethrown to the planner's
// thread at its next hand-off.
class EncoderThread {
 public:
  explicit EncoderThread(RecordEncoder& encoder) : encoder_(encoder), thread_([this] { run(); }) {}
  ~EncoderThread() {
    {
      std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    has_work_.notify_one();
    thread_.join();
  }

  template <class E>
  void push(std::uint64_t seq, const E& e, bool flush_now) {
    if (filling_.size() == used_) filling_.emplace_back();
    Item& item = filling_[used_++];
    item.record.seq = seq;
    if (E* held = std::get_if<E>(&item.record.event)) {
      *held = e;  // assigning into the held vectors reuses their memory
    } else {
      item.record.event.template emplace<E>(e);
    }
    item.flush = flush_now;
    if (flush_now || used_ >= kChunk) handOver(flush_now);
  }

  // Returns once every record pushed so far has been encoded (and, if it asked, written).
  void drain() { handOver(true); }

 private:
  static constexpr std::size_t kChunk = 256;

  struct Item {
    Record record;
    bool flush = false;
  };

  // Hands the filled chunk over (waiting while the previous one is still queued) and takes
  // back the chunk the thread encoded last, to fill again; `wait`: until all is encoded.
  void handOver(bool wait) {
    std::unique_lock<std::mutex> lock(m_);
    progress_.wait(lock, [&] { return !queued_ || error_; });
    rethrow();
    if (used_ > 0) {
      filling_.swap(chunk_);  // chunk_ held the thread's last chunk, encoded
      chunk_used_ = used_;
      used_ = 0;
      queued_ = true;
      has_work_.notify_one();
    }
    if (wait) {
      progress_.wait(lock, [&] { return (!queued_ && !busy_) || error_; });
      rethrow();
    }
  }

  void rethrow() {
    if (error_) std::rethrow_exception(error_);
  }

  void run() {
    std::vector<Item> work;
    for (;;) {
      std::size_t n = 0;
      {
        std::unique_lock<std::mutex> lock(m_);
        has_work_.wait(lock, [&] { return queued_ || stop_; });
        if (!queued_) return;  // stopping, and nothing left
        work.swap(chunk_);     // chunk_ now holds the records encoded last, for the planner
        n = chunk_used_;
        queued_ = false;
        busy_ = true;
      }
      progress_.notify_all();  // room for the next chunk
      std::exception_ptr failure;
      try {
        for (std::size_t i = 0; i < n; ++i) {
          const Item& item = work[i];
          std::visit([&](const auto& e) { encoder_.add(item.record.seq, e, item.flush); },
                     item.record.event);
        }
      } catch (...) {
        failure = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(m_);
        busy_ = false;
        if (failure && !error_) error_ = failure;
      }
      progress_.notify_all();
    }
  }

  RecordEncoder& encoder_;
  std::vector<Item> filling_;  // the planner's thread's alone
  std::size_t used_ = 0;       // records of filling_ pushed since the last hand-off
  std::mutex m_;
  std::condition_variable has_work_, progress_;
  std::vector<Item> chunk_;  // handed over (queued_), else the one encoded last
  std::size_t chunk_used_ = 0;
  bool queued_ = false, busy_ = false, stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once everything above exists
};

TraceWriter::TraceWriter(const std::string& path, Header header, const TraceWriterOptions& options)
    : path_(path),
      header_(std::move(header)),
      options_(options),
      format_(traceFormatForPath(path)),
      partial_(claimTemporaryBeside(path)),
      exceptions_at_start_(std::uncaught_exceptions()) {
  header_.schema = kSchema;
  header_.detail = detailName(options_.detail);
  try {
    encoder_ = std::make_unique<RecordEncoder>(path_, partial_, format_, options_, header_);
  } catch (...) {
    std::remove(partial_.c_str());
    throw;
  }
  if (options_.background) worker_ = std::make_unique<EncoderThread>(*encoder_);
}

TraceWriter::~TraceWriter() {
  try {
    // Unwinding an exception: the run failed, so the trace stays a .partial beside the target.
    if (std::uncaught_exceptions() > exceptions_at_start_) {
      keepPartial();
    } else {
      close();
    }
  } catch (const std::exception&) {
    // Destructors must not throw; close() is there for callers who want to know.
  }
}

template <class E>
void TraceWriter::add(const E& e, bool flush_now) {
  if (state_ != State::kOpen) throw std::runtime_error("trace " + path_ + " is already closed");
  const std::uint64_t seq = seq_++;
  if (worker_) {
    worker_->push(seq, e, flush_now);
  } else {
    encoder_->add(seq, e, flush_now);
  }
}

void TraceWriter::onBatch(const BatchEvent& e) {
  add(e, true);
}
void TraceWriter::onQuery(const QueryEvent& e) {
  add(e, false);
}
void TraceWriter::onTree(const TreeEvent& e) {
  add(e, false);
}
void TraceWriter::onSolution(const SolutionEvent& e) {
  add(e, true);
}
void TraceWriter::onEnd(const EndEvent& e) {
  add(e, true);
}

void TraceWriter::write(const Event& e) {
  const EventType t = typeOf(e);
  const bool flush_now =
      t == EventType::kBatch || t == EventType::kSolution || t == EventType::kEnd;
  std::visit([&](const auto& ev) { add(ev, flush_now); }, e);
}

void TraceWriter::flush() {
  if (state_ != State::kOpen) return;
  if (worker_) worker_->drain();
  encoder_->flush();
}

std::uint64_t batchRecordBytesAtLeast(std::uint64_t samples, std::size_t dimension) {
  // Each sample: its coordinates as 8-byte doubles, and at least a byte each for its id, the
  // length of its coordinates and its valid flag. JSON Lines writes a random double in ~18
  // characters, so its records are larger still.
  return samples * (8 * static_cast<std::uint64_t>(dimension) + 3);
}

void TraceWriter::finish() {
  std::exception_ptr failure;
  try {
    if (worker_) worker_->drain();
  } catch (...) {
    failure = std::current_exception();
  }
  worker_.reset();
  largest_ = encoder_->largest();
  try {
    encoder_->close();
  } catch (...) {
    if (!failure) failure = std::current_exception();
  }
  encoder_.reset();
  if (failure) std::rethrow_exception(failure);
}

void TraceWriter::close() {
  if (state_ != State::kOpen) return;
  try {
    finish();
    renameOver(partial_, path_);
  } catch (...) {
    state_ = State::kKept;  // what reached the file still reads, under the temporary's name
    throw;
  }
  state_ = State::kCommitted;
}

const std::string& TraceWriter::keepPartial() {
  if (state_ == State::kOpen) {
    state_ = State::kKept;
    finish();
  }
  return partial_;
}

void TraceWriter::discard() {
  if (state_ == State::kOpen) {
    try {
      finish();
    } catch (const std::exception&) {
      // Being thrown away: a write error no longer matters.
    }
  }
  if (state_ != State::kCommitted) std::remove(partial_.c_str());
  state_ = State::kDiscarded;
}

}  // namespace fdit::trace
