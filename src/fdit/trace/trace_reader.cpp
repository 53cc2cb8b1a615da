#include "fdit/trace/trace_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "fdit/common/input_error.h"
#include "fdit/common/limits.h"
#include "fdit/scene/scene_file.h"
#include "fdit/trace/binary_codec.h"
#include "fdit/trace/json_codec.h"

namespace fdit::trace {
namespace {

constexpr std::size_t kChunk = 1 << 16;

std::string hexBytes(std::string_view s) {
  std::string out;
  char buf[4];
  for (std::size_t i = 0; i < s.size() && i < 8; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", static_cast<unsigned char>(s[i]));
    out += (i ? " " : "") + std::string(buf);
  }
  return out;
}

bool sizeIsDimOrEmpty(std::size_t size, std::size_t dim) {
  return size == 0 || size == dim;
}

bool allFinite(const std::vector<double>& v) {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

}  // namespace

TraceReader::TraceReader(const std::string& path)
    : source_(ByteSource::open(path)), max_record_(limitValue(Limit::kRecordBytes)) {
  while (buf_.size() < kBinaryMagic.size() && fill()) {
  }
  if (buf_.empty()) throw InputError({path}, "the file is empty; it is not a fdit trace");
  const std::string_view start(buf_.data(), buf_.size());
  if (start[0] == '{') {
    encoding_ = Encoding::kJsonLines;
  } else if (kBinaryMagic.substr(0, start.size()) == start.substr(0, kBinaryMagic.size())) {
    if (start.size() < kBinaryMagic.size()) {
      throw InputError({path}, "the file ends inside the fdit binary magic (cut short)");
    }
    encoding_ = Encoding::kBinary;
    pos_ = kBinaryMagic.size();
  } else {
    throw InputError({path}, "not a fdit trace: it starts with bytes " + hexBytes(start) +
                                 " (expected '{' of JSON Lines, the fdit binary magic 89 46 44 "
                                 "54, or zstd data)");
  }
  if (nextFrame() != Frame::kRecord) {
    throw InputError({path}, "the file ends inside its header record (cut short after " +
                                 std::to_string(buf_offset_ + buf_.size()) + " bytes)");
  }
  try {
    header_ =
        encoding_ == Encoding::kJsonLines ? decodeJsonHeader(record_) : decodeBinaryHeader(record_);
  } catch (const SchemaError& e) {
    throw InputError({path}, e.what());
  } catch (const DecodeError& e) {
    fail(record_offset_, std::string("header: ") + e.what());
  }
  const Header& h = header_;
  if (h.dimension == 0) fail(record_offset_, "header: dimension is 0");
  if (h.lower.size() != h.dimension || h.upper.size() != h.dimension) {
    fail(record_offset_, "header: lower and upper need " + std::to_string(h.dimension) +
                             " values each (the dimension), got " + std::to_string(h.lower.size()) +
                             " and " + std::to_string(h.upper.size()));
  }
  if (h.detail != "full" && h.detail != "summary") {
    fail(record_offset_, "header: detail is '" + h.detail + "'; expected full or summary");
  }
  for (std::uint32_t a = 0; a < h.dimension; ++a) {
    if (!(std::isfinite(h.lower[a]) && std::isfinite(h.upper[a]) && h.lower[a] < h.upper[a])) {
      fail(record_offset_, "header: the bounds of axis " + std::to_string(a) +
                               " are not finite numbers with lower below upper");
    }
  }
  // The embedded scene is what renderers draw against: it must read back, as the run's, and
  // the records are checked against it and the header (run_frame.h).
  if (!h.scene_yaml.empty()) {
    try {
      const scene::Scene s = scene::loadSceneText(h.scene_yaml, "the embedded scene");
      const std::string mismatch = RunFrame::sceneMismatch(h, s);
      if (!mismatch.empty()) fail(record_offset_, "header: " + mismatch);
      frame_ = RunFrame(h, &s);
    } catch (const InputError& e) {
      if (e.where().file != "the embedded scene") throw;
      fail(record_offset_,
           std::string("header: the scene embedded in the trace cannot be rebuilt: ") + e.what());
    }
  } else {
    frame_ = RunFrame(h, nullptr);
  }
  whole_end_ = buf_offset_ + pos_;
}

TraceReader::~TraceReader() = default;

bool TraceReader::compressed() const {
  return source_->compressed();
}
const std::string& TraceReader::path() const {
  return source_->path();
}
std::uint64_t TraceReader::fileSize() const {
  return source_->fileSize();
}
const std::vector<RestartPoint>& TraceReader::frames() const {
  return source_->frames();
}
RestartPoint TraceReader::restartPointFor(std::uint64_t offset) const {
  return source_->restartPointFor(offset);
}

void TraceReader::Buffer::dropFront(std::size_t n) {
  std::memmove(bytes_.get(), bytes_.get() + n, size_ - n);
  size_ -= n;
}

char* TraceReader::Buffer::reserveBack(std::size_t n) {
  if (room() < n) {
    const std::size_t capacity = std::max({2 * capacity_, size_ + n, std::size_t(1) << 18});
    std::unique_ptr<char[]> grown(new char[capacity]);  // not zero-filled
    if (size_ > 0) std::memcpy(grown.get(), bytes_.get(), size_);
    bytes_ = std::move(grown);
    capacity_ = capacity;
  }
  return bytes_.get() + size_;
}

bool TraceReader::fill() {
  // The bytes already framed leave only when a chunk would not fit behind the rest.
  if (pos_ > 0 && buf_.room() < kChunk) {
    buf_.dropFront(pos_);
    buf_offset_ += pos_;
    pos_ = 0;
  }
  char* at = buf_.reserveBack(kChunk);
  const std::size_t n = source_->read(at, kChunk);
  buf_.grew(n);
  return n > 0;
}

TraceReader::Frame TraceReader::nextFrame() {
  for (;;) {
    const std::size_t avail = buf_.size() - pos_;
    if (encoding_ == Encoding::kJsonLines) {
      const char* from = buf_.data() + pos_ + scan_;
      const void* nl = std::memchr(from, '\n', avail - scan_);
      if (nl) {
        const std::size_t end = static_cast<const char*>(nl) - buf_.data();
        if (end - pos_ > max_record_) {
          fail(buf_offset_ + pos_, "a line longer than " + describeLimit(Limit::kRecordBytes));
        }
        record_ = std::string_view(buf_.data() + pos_, end - pos_);
        record_offset_ = buf_offset_ + pos_;
        pos_ = end + 1;
        scan_ = 0;
        return Frame::kRecord;
      }
      scan_ = avail;
      if (scan_ > max_record_) {
        fail(buf_offset_ + pos_, "a line longer than " + describeLimit(Limit::kRecordBytes));
      }
    } else if (avail >= kFrameHeaderSize) {
      const FrameHeader fh = readFrameHeader(buf_.data() + pos_);
      if (fh.body_size > kMaxFrameBody) {
        fail(buf_offset_ + pos_,
             "frame length " + std::to_string(fh.body_size) + " is beyond any record's (damaged)");
      }
      if (fh.body_size > max_record_) {
        fail(buf_offset_ + pos_, "a record of " + formatBytes(fh.body_size) + ", above " +
                                     describeLimit(Limit::kRecordBytes));
      }
      if (avail >= kFrameHeaderSize + fh.body_size) {
        const std::string_view body(buf_.data() + pos_ + kFrameHeaderSize, fh.body_size);
        if (frameChecksum(body) != fh.checksum) {
          fail(buf_offset_ + pos_, "checksum mismatch (the record is damaged)");
        }
        record_ = body;
        record_offset_ = buf_offset_ + pos_;
        pos_ += kFrameHeaderSize + fh.body_size;
        return Frame::kRecord;
      }
    }
    if (!fill()) return Frame::kEnd;
  }
}

bool TraceReader::advance(RecordKey& key) {
  have_record_ = false;
  ++record_number_;
  const Frame f = nextFrame();
  if (f == Frame::kEnd) {
    --record_number_;
    whole_end_ = buf_offset_ + pos_;
    if (seen_end_ && pos_ < buf_.size()) {
      fail(whole_end_, "bytes after the end record");
    }
    checkCutFrame();
    truncated_ = !seen_end_ || source_->endedInsideFrame();
    return false;
  }
  if (seen_end_) fail(record_offset_, "a record after the end record");
  try {
    key = encoding_ == Encoding::kJsonLines ? peekJson(record_) : peekBinary(record_);
  } catch (const DecodeError& e) {
    fail(record_offset_, e.what());
  }
  checkKey(key);
  key_ = key;
  have_record_ = true;
  whole_end_ = buf_offset_ + pos_;
  seen_end_ = key.type == EventType::kEnd;
  return true;
}

void TraceReader::checkCutFrame() {
  // A plain binary file that ends inside a frame: cut short, unless the frame's length is what
  // is wrong (a compressed file's frames have zstd's own checksums).
  if (encoding_ != Encoding::kBinary || source_->compressed() ||
      buf_.size() - pos_ <= kFrameHeaderSize) {
    return;
  }
  const std::string_view rest = std::string_view(buf_.data(), buf_.size()).substr(pos_);
  if (const auto next = wholeFrameWithin(rest, next_seq_ + 1)) {
    ++record_number_;
    fail(buf_offset_ + pos_,
         "frame length " + std::to_string(readFrameHeader(rest.data()).body_size) +
             " reaches past the end of the file, but the next record (seq " +
             std::to_string(next_seq_ + 1) + ") follows whole at byte " +
             std::to_string(buf_offset_ + pos_ + *next) + ": the length is damaged");
  }
}

void TraceReader::checkKey(const RecordKey& key) {
  if (key.seq != next_seq_) {
    fail(record_offset_, "seq " + std::to_string(key.seq) + " where " + std::to_string(next_seq_) +
                             " was expected");
  }
  if (key.seq == 0 && (key.type != EventType::kBatch || key.batch != 0)) {
    fail(record_offset_, std::string("the first record is a ") + typeName(key.type) +
                             " record of batch " + std::to_string(key.batch) +
                             "; a run begins with batch 0, its start and goals");
  }
  ++next_seq_;
  if (ordered_ && key.iteration < last_.iteration) {
    fail(record_offset_, "iteration goes back from " + std::to_string(last_.iteration) + " to " +
                             std::to_string(key.iteration));
  }
  if (ordered_ && key.batch < last_.batch) {
    fail(record_offset_, "batch goes back from " + std::to_string(last_.batch) + " to " +
                             std::to_string(key.batch));
  }
  if (key.type == EventType::kQuery) {
    if (have_query_ && key.query <= last_query_) {
      fail(record_offset_, "query number " + std::to_string(key.query) + " after query " +
                               std::to_string(last_query_) + " (they must increase)");
    }
    have_query_ = true;
    last_query_ = key.query;
  }
  last_ = key;
  ordered_ = true;
}

void TraceReader::decode(Record& out) {
  if (!have_record_) throw std::logic_error("TraceReader::decode without a record");
  try {
    if (encoding_ == Encoding::kJsonLines) {
      decodeJson(record_, out);
    } else {
      decodeBinary(record_, out);
    }
  } catch (const DecodeError& e) {
    fail(record_offset_, e.what());
  }
  if (out.seq != key_.seq || typeOf(out.event) != key_.type) {
    fail(record_offset_, "the record's type and seq disagree with its first fields");
  }
  checkRecord(out);
}

bool TraceReader::next(Record& out) {
  RecordKey key;
  if (!advance(key)) return false;
  decode(out);
  return true;
}

void TraceReader::checkRecord(const Record& r) const {
  // Every check tests first and builds its message only when it fails: the messages are most
  // of the work otherwise (validate reads every record of a trace of millions).
  const std::size_t n = header_.dimension;
  const auto need = [&](bool ok, const auto& what) {
    if (!ok) fail(record_offset_, what());
  };
  const auto dim = [n] { return std::to_string(n); };
  if (const auto* b = std::get_if<BatchEvent>(&r.event)) {
    for (std::size_t i = 0; i < b->added.size(); ++i) {
      const std::vector<double>& x = b->added[i].x;
      const auto at = [i] { return "added[" + std::to_string(i) + "].x has "; };
      need(x.size() == n, [&] {
        return at() + std::to_string(x.size()) + " coordinates; the trace's dimension is " + dim();
      });
      need(allFinite(x), [&] { return at() + "a coordinate that is not a finite number"; });
    }
    const std::string mismatch = frame_.batchMismatch(*b);
    need(mismatch.empty(), [&] { return mismatch; });
  } else if (const auto* q = std::get_if<QueryEvent>(&r.event)) {
    need(q->centre.size() == n, [&] {
      return "centre has " + std::to_string(q->centre.size()) +
             " coordinates; the trace's dimension is " + dim();
    });
    need(allFinite(q->centre),
         [] { return "centre has a coordinate that is not a finite number"; });
    const std::string outside = frame_.centreMismatch(q->centre);
    need(outside.empty(), [&] { return "centre " + outside; });
    need(q->steps.empty() || q->chosen_step < q->steps.size(), [&] {
      return "chosen_step " + std::to_string(q->chosen_step) + " but only " +
             std::to_string(q->steps.size()) + " steps";
    });
    for (std::size_t i = 0; i < q->steps.size(); ++i) {
      const RefinementStep& s = q->steps[i];
      const auto at = [i] { return "steps[" + std::to_string(i) + "]."; };
      const auto sized = [&](std::size_t size, const char* field) {
        need(sizeIsDimOrEmpty(size, n),
             [&] { return at() + field + " must have " + dim() + " values or none"; });
      };
      sized(s.direction.size(), "direction");
      sized(s.resultant.size(), "resultant");
      sized(s.ellipsoid.v.size(), "ellipsoid_v");
      sized(s.ellipsoid.axis_direction.size(), "ellipsoid_axis_direction");
      const std::string& model = s.ellipsoid.model;
      need(model == "axis" || model == "oriented" || model == "arm", [&] {
        return at() + "ellipsoid_model is '" + model + "'; expected axis, oriented or arm";
      });
      need(header_.detail == "full" || s.charges.empty(),
           [&] { return at() + "charges: a summary trace holds no charges"; });
      for (std::size_t c = 0; c < s.charges.size(); ++c) {
        const Charge& ch = s.charges[c];
        const auto cat = [&] { return at() + "charges[" + std::to_string(c) + "]."; };
        need(ch.sign == 1 || ch.sign == -1,
             [&] { return cat() + "sign is " + std::to_string(ch.sign) + "; expected 1 or -1"; });
        need(sizeIsDimOrEmpty(ch.force.size(), n),
             [&] { return cat() + "force must have " + dim() + " values or none"; });
      }
    }
  }
}

RecordLocation TraceReader::location() const {
  return {source_->restartPointFor(record_offset_), record_offset_, key_.seq};
}

void TraceReader::seek(const RecordLocation& at) {
  source_->seek(at.restart);
  buf_.clear();
  pos_ = 0;
  scan_ = 0;
  buf_offset_ = at.restart.decoded_offset;
  while (buf_offset_ + buf_.size() < at.offset || buf_.empty()) {
    buf_offset_ += buf_.size();
    buf_.clear();
    if (!fill()) fail(at.offset, "the trace ends before this position");
  }
  pos_ = static_cast<std::size_t>(at.offset - buf_offset_);
  next_seq_ = at.seq;
  record_number_ = at.seq;
  ordered_ = false;
  have_query_ = false;
  seen_end_ = false;
  truncated_ = false;
  have_record_ = false;
}

std::string TraceReader::place(std::uint64_t offset) const {
  std::string s = "record at byte " + std::to_string(offset);
  if (source_->compressed()) s += " of the decompressed data";
  if (encoding_ == Encoding::kJsonLines) {
    s += " (line " + std::to_string(record_number_ + 1) + ")";
  } else {
    s += " (record " + std::to_string(record_number_) + ")";
  }
  return s;
}

void TraceReader::fail(std::uint64_t offset, const std::string& what) const {
  throw InputError({source_->path()}, place(offset) + ": " + what);
}

}  // namespace fdit::trace
