#include "trace/trace_writer.h"

#include <zstd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "common/usage_error.h"
#include "trace/binary_codec.h"
#include "trace/json_codec.h"

namespace fdit::trace {

// Where encoded bytes go: the file, compressed or not. Each write() reaches the operating
// system before it returns (no stdio buffering left behind), so SIGKILL loses nothing written.
class TraceSink {
 public:
  TraceSink(const std::string& path, const TraceFormat& format, int level) : path_(path) {
    file_ = std::fopen(path.c_str(), "wb");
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
      throw std::runtime_error("error writing trace " + path_ + ": " + std::strerror(errno));
    }
  }

  void close() {
    if (!file_) return;
    const int r = std::fclose(file_);
    file_ = nullptr;
    if (r != 0)
      throw std::runtime_error("error closing trace " + path_ + ": " + std::strerror(errno));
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

TraceWriter::TraceWriter(const std::string& path, Header header, const TraceWriterOptions& options)
    : path_(path),
      header_(std::move(header)),
      options_(options),
      format_(traceFormatForPath(path)),
      encode_{options.detail == TraceDetail::kFull} {
  header_.schema = kSchema;
  header_.detail = detailName(options_.detail);
  sink_ = std::make_unique<TraceSink>(path, format_, options_.zstd_level);
  if (format_.encoding == Encoding::kJsonLines) {
    appendJson(buffer_, header_);
  } else {
    buffer_.append(kBinaryMagic);
    appendBinary(buffer_, header_);
  }
  flush();
}

TraceWriter::~TraceWriter() {
  try {
    close();
  } catch (const std::exception&) {
    // Destructors must not throw; close() is there for callers who want to know.
  }
}

template <class E>
void TraceWriter::add(const E& e, bool flush_now) {
  if (format_.encoding == Encoding::kJsonLines) {
    appendJson(buffer_, seq_, e, encode_);
  } else {
    appendBinary(buffer_, seq_, e, encode_);
  }
  ++seq_;
  if (flush_now || buffer_.size() >= options_.flush_bytes) flush();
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
  std::visit(
      [&](const auto& ev) {
        add(ev, typeOf(e) == EventType::kBatch || typeOf(e) == EventType::kSolution ||
                    typeOf(e) == EventType::kEnd);
      },
      e);
}

void TraceWriter::flush() {
  if (buffer_.empty()) return;
  sink_->write(buffer_);
  buffer_.clear();
}

void TraceWriter::close() {
  if (!sink_) return;
  flush();
  sink_->close();
}

}  // namespace fdit::trace
