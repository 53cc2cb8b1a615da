#pragma once

// Reads a trace file of either encoding, plain or zstd-compressed, detected from its bytes
// (not its name). Events stream in order with bounded memory; a file cut short reads up to its
// last whole record and says so; a damaged record or a foreign schema is an InputError naming
// the file, the byte offset and the line (JSON) or record number (binary).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "fdit/trace/byte_source.h"
#include "fdit/trace/record_codec.h"
#include "fdit/trace/run_frame.h"

namespace fdit::trace {

// Where a record begins: enough to jump there (TraceReader::seek) without reading what precedes.
struct RecordLocation {
  RestartPoint restart;      // where decoding starts (a zstd frame, or the record itself)
  std::uint64_t offset = 0;  // the record's first byte in the decoded stream
  std::uint64_t seq = 0;     // the record's sequence number
};

class TraceReader {
 public:
  // Opens the file and reads its header.
  explicit TraceReader(const std::string& path);
  ~TraceReader();
  TraceReader(const TraceReader&) = delete;
  TraceReader& operator=(const TraceReader&) = delete;

  const Header& header() const { return header_; }
  Encoding encoding() const { return encoding_; }
  bool compressed() const;
  const std::string& path() const;
  std::uint64_t fileSize() const;

  // Moves to the next record and reads its identifying fields (type, seq, iteration, batch,
  // query) without decoding the rest; false at the end of the whole records. Checks that seq
  // counts up by one and that iteration, batch and query never go back.
  bool advance(RecordKey& key);
  // Decodes the record advance() moved to, checking every field.
  void decode(Record& out);
  // advance() + decode().
  bool next(Record& out);
  // Where the record advance() moved to begins.
  RecordLocation location() const;

  // Continue reading at a record found earlier (by location()); its predecessors are not read.
  void seek(const RecordLocation& at);

  // After advance() returned false: whether the trace stops before its end record (a cut file,
  // a killed run), and the decoded-stream offset just past the last whole record.
  bool truncated() const { return truncated_; }
  std::uint64_t truncatedAt() const { return whole_end_; }
  // Restart points seen so far (zstd frames); what an index keeps to jump into the file.
  const std::vector<RestartPoint>& frames() const;
  RestartPoint restartPointFor(std::uint64_t offset) const;

 private:
  enum class Frame { kRecord, kEnd };
  Frame nextFrame();
  bool fill();
  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const;
  std::string place(std::uint64_t offset) const;
  void checkKey(const RecordKey& key);
  void checkCutFrame();
  void checkRecord(const Record& r) const;

  std::unique_ptr<ByteSource> source_;
  std::uint64_t max_record_;  // Limit::kRecordBytes
  Header header_;
  RunFrame frame_;  // what the records must agree with: the header's bounds, start and goal
  Encoding encoding_ = Encoding::kJsonLines;

  // Decoded bytes, grown without zero-filling and moved to the front only when the space
  // behind them runs out (a reader pushes every decoded byte of a trace through it).
  class Buffer {
   public:
    const char* data() const { return bytes_.get(); }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    void clear() { size_ = 0; }
    std::size_t room() const { return capacity_ - size_; }
    void dropFront(std::size_t n);
    char* reserveBack(std::size_t n);  // room for n more bytes; returns where they go
    void grew(std::size_t n) { size_ += n; }

   private:
    std::unique_ptr<char[]> bytes_;
    std::size_t size_ = 0, capacity_ = 0;
  };
  Buffer buf_;  // decoded bytes [buf_offset_, buf_offset_ + size)
  std::uint64_t buf_offset_ = 0;
  std::size_t pos_ = 0;   // first byte not yet framed
  std::size_t scan_ = 0;  // JSON: bytes from pos_ already searched for '\n'

  std::string_view record_;  // the record advance() found (JSON: without '\n')
  std::uint64_t record_offset_ = 0;
  std::uint64_t record_number_ = 0;  // 0 is the header: JSON line = number + 1
  RecordKey key_;
  bool have_record_ = false;

  std::uint64_t next_seq_ = 0;
  bool ordered_ = false;  // whether last_ holds a predecessor to compare with
  RecordKey last_;
  bool have_query_ = false;
  std::uint64_t last_query_ = 0;
  bool seen_end_ = false;
  bool truncated_ = false;
  std::uint64_t whole_end_ = 0;
};

}  // namespace fdit::trace
