#include "fdit/trace/index_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <type_traits>

#include "fdit/common/fresh_buffer.h"
#include "fdit/common/limits.h"
#include "fdit/trace/binary_codec.h"
#include "fdit/trace/index_temp_files.h"

namespace fdit::trace {

namespace {

constexpr std::string_view kIndexMagic{
    "\x89"
    "FDI\r\n\x1a\n",
    8};
// Bumped whenever what an index holds or how it is laid out changes: an older file is rebuilt.
constexpr std::uint32_t kIndexFormat = 2;  // 2: each query's steps and Phi drop
constexpr std::size_t kEdgeBytes = 64 * 1024;
constexpr std::size_t kPreambleSize = 8 + 4 + (8 + 8 + 4 + 4) + 8 + 4;

class Out {
 public:
  explicit Out(std::string& s) : s_(s) {}
  void u8(std::uint8_t v) { s_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) { fixed(v); }
  void u64(std::uint64_t v) { fixed(v); }
  void raw(std::string_view v) { s_.append(v); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    fixed(bits);
  }

 private:
  template <class T>
  void fixed(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) s_.push_back(static_cast<char>(v >> (8 * i)));
  }
  std::string& s_;
};

// Reads what Out wrote; ok() turns false at the first read past the end (and stays false).
class In {
 public:
  explicit In(std::string_view s) : s_(s) {}
  bool ok() const { return ok_; }
  bool atEnd() const { return pos_ == s_.size(); }
  std::size_t left() const { return s_.size() - pos_; }
  std::uint8_t u8() { return static_cast<std::uint8_t>(fixed<std::uint8_t>()); }
  std::uint32_t u32() { return fixed<std::uint32_t>(); }
  std::uint64_t u64() { return fixed<std::uint64_t>(); }
  double f64() {
    const std::uint64_t bits = u64();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::string_view bytes(std::uint64_t n) {
    if (!ok_ || n > left()) {
      ok_ = false;
      return {};
    }
    const std::string_view v = s_.substr(pos_, n);
    pos_ += n;
    return v;
  }
  // A list length that the remaining bytes can hold at `each` bytes an element.
  std::uint64_t count(std::size_t each) {
    const std::uint64_t n = u64();
    if (ok_ && n > left() / each) ok_ = false;
    return ok_ ? n : 0;
  }

 private:
  template <class T>
  T fixed() {
    if (!ok_ || left() < sizeof(T)) {
      ok_ = false;
      return 0;
    }
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      v |= static_cast<T>(static_cast<T>(static_cast<unsigned char>(s_[pos_ + i])) << (8 * i));
    }
    pos_ += sizeof(T);
    return v;
  }
  std::string_view s_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

void putFingerprint(Out& o, const TraceFingerprint& f) {
  o.u64(f.size);
  o.u64(static_cast<std::uint64_t>(f.mtime_ns));
  o.u32(f.head_crc);
  o.u32(f.tail_crc);
}

TraceFingerprint getFingerprint(In& in) {
  TraceFingerprint f;
  f.size = in.u64();
  f.mtime_ns = static_cast<std::int64_t>(in.u64());
  f.head_crc = in.u32();
  f.tail_crc = in.u32();
  return f;
}

std::int64_t nanoseconds(const timespec& t) {
  return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}

bool readAt(int fd, std::uint64_t offset, std::string& out, std::size_t n) {
  out.resize(n);
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::pread(fd, &out[got], n - got, static_cast<off_t>(offset + got));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    got += static_cast<std::size_t>(r);
  }
  return true;
}

// A file's bytes in a buffer that is neither zeroed first nor faulted in page by page
// (fresh_buffer.h): a 10 MB index is read once, and its replay log is then used where it
// lies (IndexTables::get).
struct FileBytes {
  FreshBuffer buffer;
  std::string_view view() const {
    return {reinterpret_cast<const char*>(buffer.data()), buffer.size()};
  }
};

// The whole of a regular file of at most `max` bytes (a FIFO or a device in the index's place
// is not read: it could block or never end).
std::shared_ptr<const FileBytes> slurpRegularFile(const std::string& path, std::uint64_t max) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return nullptr;
  struct stat st;
  std::shared_ptr<FileBytes> bytes;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size >= 0 &&
      static_cast<std::uint64_t>(st.st_size) <= max) {
    auto b = std::make_shared<FileBytes>();
    b->buffer = FreshBuffer(static_cast<std::size_t>(st.st_size));
    const std::size_t size = b->buffer.size();
    std::size_t got = 0;
    bool ok = true;
    while (ok && got < size) {
      const ssize_t r = ::pread(fd, b->buffer.data() + got, size - got, static_cast<off_t>(got));
      if (r < 0 && errno == EINTR) continue;
      ok = r > 0;
      if (ok) got += static_cast<std::size_t>(r);
    }
    if (ok) bytes = std::move(b);
  }
  ::close(fd);
  return bytes;
}

bool writeAll(int fd, const char* data, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd, data + done, n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    done += static_cast<std::size_t>(w);
  }
  return true;
}

IndexWriteHook write_hook = nullptr;

}  // namespace

void setIndexWriteHookForTesting(IndexWriteHook hook) {
  write_hook = hook;
}

// Every field of a TraceIndex, in the order the file holds them.
struct IndexTables {
  static void put(Out& o, const TraceIndex& ix) {
    o.u8(ix.compressed_);
    o.u8(ix.truncated_);
    o.u8(ix.has_log_);
    o.u64(ix.truncated_at_);
    o.u64(ix.records_);
    for (std::uint64_t c : ix.counts_) o.u64(c);
    o.u64(ix.frames_.size());
    for (const RestartPoint& p : ix.frames_) o.u64(p.file_offset), o.u64(p.decoded_offset);
    o.u64(ix.checkpoints_.size());
    for (std::uint64_t c : ix.checkpoints_) o.u64(c);
    o.u64(ix.queries_.size());
    for (const auto& q : ix.queries_) {
      o.u64(q.query), o.u64(q.seq), o.u64(q.offset), o.u64(q.iteration), o.u32(q.batch);
      o.u32(q.steps), o.f64(q.phi_drop);
    }
    o.u64(ix.batches_.size());
    for (const auto& b : ix.batches_) o.u32(b.batch), o.u64(b.seq), o.u64(b.offset);
    o.u64(ix.timed_.size());
    for (const auto& t : ix.timed_) o.u64(t.seq), o.f64(t.wall_time);
    o.u64(ix.solutions_.size());
    for (std::uint64_t s : ix.solutions_) o.u64(s);
    o.u64(ix.log_.size());
    o.raw(ix.log_);
  }

  // `owner` holds the bytes `in` reads: the log is left in them. Without one it is copied.
  static std::optional<TraceIndex> get(In& in, std::shared_ptr<const void> owner) {
    TraceIndex ix;
    ix.compressed_ = in.u8() != 0;
    ix.truncated_ = in.u8() != 0;
    ix.has_log_ = in.u8() != 0;
    ix.truncated_at_ = in.u64();
    ix.records_ = in.u64();
    for (std::uint64_t& c : ix.counts_) c = in.u64();
    ix.frames_.resize(in.count(16));
    for (RestartPoint& p : ix.frames_) p.file_offset = in.u64(), p.decoded_offset = in.u64();
    ix.checkpoints_.resize(in.count(8));
    for (std::uint64_t& c : ix.checkpoints_) c = in.u64();
    ix.queries_.resize(in.count(48));
    for (auto& q : ix.queries_) {
      q.query = in.u64(), q.seq = in.u64(), q.offset = in.u64(), q.iteration = in.u64();
      q.batch = in.u32();
      q.steps = in.u32(), q.phi_drop = in.f64();
    }
    ix.batches_.resize(in.count(20));
    for (auto& b : ix.batches_) b.batch = in.u32(), b.seq = in.u64(), b.offset = in.u64();
    ix.timed_.resize(in.count(16));
    for (auto& t : ix.timed_) t.seq = in.u64(), t.wall_time = in.f64();
    ix.solutions_.resize(in.count(8));
    for (std::uint64_t& s : ix.solutions_) s = in.u64();
    const std::string_view log = in.bytes(in.count(1));
    if (owner) {
      ix.log_ = log;
      ix.log_owner_ = std::move(owner);
    } else {
      auto copy = std::make_shared<std::string>(log);
      ix.log_ = *copy;
      ix.log_owner_ = std::move(copy);
    }
    if (!in.ok() || !in.atEnd() || !consistent(ix)) return std::nullopt;
    return ix;
  }

  // What the accessors rely on, so that even an index with a right checksum and wrong
  // contents cannot make them index out of range.
  static bool consistent(const TraceIndex& ix) {
    const std::uint64_t stride = TraceIndex::kStride;
    if (ix.checkpoints_.size() != (ix.records_ + stride - 1) / stride) return false;
    std::uint64_t counted = 0;
    for (std::uint64_t c : ix.counts_) counted += c;
    if (counted != ix.records_ || ix.queries_.size() != ix.count(EventType::kQuery)) return false;
    for (std::size_t i = 0; i < ix.queries_.size(); ++i) {
      if (ix.queries_[i].seq >= ix.records_) return false;
      if (i > 0 && (ix.queries_[i].query <= ix.queries_[i - 1].query ||
                    ix.queries_[i].seq <= ix.queries_[i - 1].seq)) {
        return false;
      }
    }
    for (std::size_t i = 0; i < ix.batches_.size(); ++i) {
      if (ix.batches_[i].seq >= ix.records_) return false;
      if (i > 0 && (ix.batches_[i].batch <= ix.batches_[i - 1].batch ||
                    ix.batches_[i].seq <= ix.batches_[i - 1].seq)) {
        return false;
      }
    }
    for (const auto& t : ix.timed_) {
      if (t.seq >= ix.records_) return false;
    }
    for (std::uint64_t s : ix.solutions_) {
      if (s >= ix.records_) return false;
    }
    return true;
  }
};

std::string indexPathFor(const std::string& trace_path) {
  return trace_path + ".fdidx";
}

std::optional<TraceFingerprint> fingerprintOf(const std::string& trace_path) {
  const int fd = ::open(trace_path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat st;
  std::optional<TraceFingerprint> f;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    TraceFingerprint fp;
    fp.size = static_cast<std::uint64_t>(st.st_size);
    fp.mtime_ns = nanoseconds(st.st_mtim);
    const std::size_t edge = static_cast<std::size_t>(std::min<std::uint64_t>(fp.size, kEdgeBytes));
    std::string head, tail;
    if (readAt(fd, 0, head, edge) && readAt(fd, fp.size - edge, tail, edge)) {
      fp.head_crc = frameChecksum(head);
      fp.tail_crc = frameChecksum(tail);
      f = fp;
    }
  }
  ::close(fd);
  return f;
}

std::string encodeIndex(const TraceIndex& index, const TraceFingerprint& of) {
  std::string body;
  Out b(body);
  IndexTables::put(b, index);
  std::string file(kIndexMagic);
  Out o(file);
  o.u32(kIndexFormat);
  putFingerprint(o, of);
  o.u64(body.size());
  o.u32(frameChecksum(body));
  file += body;
  return file;
}

namespace {

std::optional<TraceIndex> decodeIndexIn(std::string_view bytes, const TraceFingerprint& expected,
                                        std::shared_ptr<const void> owner) {
  if (bytes.size() < kPreambleSize || bytes.substr(0, kIndexMagic.size()) != kIndexMagic) {
    return std::nullopt;
  }
  In in(bytes.substr(kIndexMagic.size()));
  if (in.u32() != kIndexFormat) return std::nullopt;
  if (!(getFingerprint(in) == expected)) return std::nullopt;
  const std::uint64_t size = in.u64();
  const std::uint32_t crc = in.u32();
  if (!in.ok() || size != in.left()) return std::nullopt;
  const std::string_view body = in.bytes(size);
  if (frameChecksum(body) != crc) return std::nullopt;
  In tables(body);
  return IndexTables::get(tables, std::move(owner));
}

}  // namespace

std::optional<TraceIndex> decodeIndex(std::string_view bytes, const TraceFingerprint& expected) {
  return decodeIndexIn(bytes, expected, nullptr);
}

std::optional<TraceIndex> loadIndexFile(const std::string& trace_path) {
  const auto fp = fingerprintOf(trace_path);
  if (!fp) return std::nullopt;
  // An index holds less than the trace decodes to, which the reader bounds (byte_source.cpp).
  const std::uint64_t ratio = limitValue(Limit::kTraceExpansion) + 1;
  const std::uint64_t max = fp->size > 0 && ratio > (std::uint64_t(1) << 62) / fp->size
                                ? UINT64_MAX
                                : (std::uint64_t(64) << 20) + ratio * fp->size;
  const auto bytes = slurpRegularFile(indexPathFor(trace_path), max);
  if (!bytes) return std::nullopt;
  auto index = decodeIndexIn(bytes->view(), *fp, bytes);
  if (index && !index->hasReplayLog()) return std::nullopt;  // IndexedTrace keeps it
  return index;
}

bool saveIndexFile(const std::string& trace_path, const TraceIndex& index) {
  const auto fp = fingerprintOf(trace_path);
  if (!fp) return false;
  timespec now{};
  ::clock_gettime(CLOCK_REALTIME, &now);
  if (nanoseconds(now) - fp->mtime_ns < std::int64_t(kSettleSeconds) * 1000000000) return false;
  const std::string bytes = encodeIndex(index, *fp);
  const std::string target = indexPathFor(trace_path);
  removeStaleIndexTemps(target, nanoseconds(now));
  const std::string temp = indexTempPathFor(target);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  // In two halves only so that a test can stop a writer between them (the hook).
  const std::size_t half = bytes.size() / 2;
  bool ok = writeAll(fd, bytes.data(), half);
  if (ok && write_hook) write_hook();
  ok = ok && writeAll(fd, bytes.data() + half, bytes.size() - half);
  ok = ::close(fd) == 0 && ok;
  if (!ok || ::rename(temp.c_str(), target.c_str()) != 0) {
    ::unlink(temp.c_str());
    return false;
  }
  return true;
}

}  // namespace fdit::trace
