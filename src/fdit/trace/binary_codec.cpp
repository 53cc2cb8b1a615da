#include "fdit/trace/binary_codec.h"

#include <libdeflate.h>

#include <algorithm>
#include <cstring>
#include <optional>

#include "fdit/trace/records/schema.h"

namespace fdit::trace {
namespace {

// ---- encoding -------------------------------------------------------------------------------

// Writes v at p, 7 bits a byte, low first; returns the end.
char* putVarintAt(char* p, std::uint64_t v) {
  while (v >= 0x80) {
    *p++ = static_cast<char>((v & 0x7F) | 0x80);
    v >>= 7;
  }
  *p++ = static_cast<char>(v);
  return p;
}

// Writes x's bits at p, little-endian whatever the machine (the compiler makes this one store
// on x86); returns the end.
char* putDoubleAt(char* p, double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  for (int i = 0; i < 8; ++i) p[i] = static_cast<char>((bits >> (8 * i)) & 0xFF);
  return p + 8;
}

// Writes through a raw pointer into `out`, grown a chunk at a time and cut to the bytes used
// by finish(): appending byte by byte to the string (a capacity check and a terminator each)
// cost a quarter of a full trace's writing time.
class BinaryEmitter {
 public:
  BinaryEmitter(std::string& out, bool charges) : out_(out), used_(out.size()), charges_(charges) {}

  template <class T>
  void field(const char*, const T& value) {
    put(value);
  }
  template <class T>
  void list(const char*, const std::vector<T>& items) {
    if constexpr (std::is_same_v<T, Charge>) {
      if (!charges_) return varint(0);
      return putCharges(items);
    }
    varint(items.size());
    for (const auto& item : items) describe(*this, item);
  }
  template <class T>
  void group(const char*, const T& record) {
    describe(*this, record);
  }

  void varint(std::uint64_t v) {
    char* const p = room(kMaxVarint);
    used_ -= kMaxVarint - static_cast<std::size_t>(putVarintAt(p, v) - p);
  }
  void put(std::uint64_t v) { varint(v); }
  void put(std::uint32_t v) { varint(v); }
  void put(int v) {  // zigzag, so small negatives stay short
    const auto u = static_cast<std::uint32_t>(v);
    varint((u << 1) ^ (v < 0 ? 0xFFFFFFFFu : 0u));
  }
  void put(std::int8_t v) { *room(1) = static_cast<char>(v); }
  void put(bool b) { *room(1) = static_cast<char>(b ? 1 : 0); }
  void put(TreeEvent::Kind k) { *room(1) = static_cast<char>(k); }
  void put(double x) { putDoubleAt(room(8), x); }
  template <class T>
  void put(const std::vector<T>& values) {
    varint(values.size());
    if constexpr (std::is_same_v<T, double> && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) {
      // The bytes put(double) writes one by one, in one copy: most of a full trace is doubles.
      if (!values.empty()) {
        std::memcpy(room(values.size() * sizeof(double)), values.data(),
                    values.size() * sizeof(double));
      }
    } else {
      for (const auto& v : values) put(v);
    }
  }
  void put(const std::string& s) {
    varint(s.size());
    std::memcpy(room(s.size()), s.data(), s.size());
  }
  void put(const char* s) { put(std::string(s)); }
  void put(const std::vector<std::pair<std::string, std::string>>& params) {
    varint(params.size());
    for (const auto& [name, value] : params) {
      put(name);
      put(value);
    }
  }

  // describe(Charge)'s fields, in its order and encoding, with the room for the whole list
  // taken once: charges are most of a full trace's records, and checking for room field by
  // field was most of their encoding.
  void putCharges(const std::vector<Charge>& charges) {
    varint(charges.size());
    static_assert(sizeof(SampleId) <= 4 && sizeof(double) == 8);
    constexpr std::size_t kFixed = 5 + 1 + 8 + 8 + kMaxVarint;  // all but the force's doubles
    std::size_t most = 0;
    for (const Charge& c : charges) most += kFixed + 8 * c.force.size();
    char* const start = room(most);
    char* p = start;
    for (const Charge& c : charges) {
      p = putVarintAt(p, c.id);
      *p++ = static_cast<char>(c.sign);
      p = putDoubleAt(p, c.distance);
      p = putDoubleAt(p, c.metric_distance);
      p = putVarintAt(p, c.force.size());
      if constexpr (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) {
        if (!c.force.empty()) std::memcpy(p, c.force.data(), 8 * c.force.size());
        p += 8 * c.force.size();
      } else {
        for (const double f : c.force) p = putDoubleAt(p, f);
      }
    }
    used_ -= most - static_cast<std::size_t>(p - start);
  }

  // Cuts `out` to what was written; call once, after the last put.
  void finish() { out_.resize(used_); }

 private:
  static constexpr std::size_t kMaxVarint = 10;  // 64 bits, 7 a byte

  static constexpr std::size_t kChunk = 1024;

  // `n` bytes to write at, taken as used.
  char* room(std::size_t n) {
    if (used_ + n > out_.size()) out_.resize(used_ + std::max(n, kChunk));
    char* p = out_.data() + used_;
    used_ += n;
    return p;
  }

  std::string& out_;
  std::size_t used_;
  bool charges_;
};

void putU32(char* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}

std::uint32_t getU32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}

// Writes the frame header once the body (appended by `body`) is complete.
template <class F>
void appendFrame(std::string& out, F&& body) {
  const std::size_t start = out.size();
  out.append(kFrameHeaderSize, '\0');
  body();
  const std::string_view b(out.data() + start + kFrameHeaderSize,
                           out.size() - start - kFrameHeaderSize);
  putU32(&out[start], static_cast<std::uint32_t>(b.size()));
  putU32(&out[start + 4], frameChecksum(b));
}

template <class E>
void appendEvent(std::string& out, std::uint64_t seq, const E& e, const EncodeOptions& o) {
  appendFrame(out, [&] {
    BinaryEmitter b(out, o.charges);
    b.put(static_cast<std::int8_t>(eventTypeOf<E>()));
    b.varint(seq);
    describe(b, e);
    b.finish();
  });
}

// ---- decoding -------------------------------------------------------------------------------

class BinaryCursor {
 public:
  explicit BinaryCursor(std::string_view body) : s_(body) {}

  template <class T>
  void field(const char* name, T& value) {
    name_ = name;
    get(value);
  }
  template <class T>
  void list(const char* name, std::vector<T>& items) {
    name_ = name;
    // Items already there are overwritten field by field (describe() sets every field), so a
    // record decoded into the last one of its type reuses its lists' memory.
    items.resize(count());
    for (auto& item : items) describe(*this, item);
  }
  template <class T>
  void group(const char*, T& record) {
    describe(*this, record);
  }

  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const unsigned char c = byte();
      v |= std::uint64_t(c & 0x7F) << shift;
      if (!(c & 0x80)) {
        if (shift == 63 && c > 1) fail("an integer too large for 64 bits");
        return v;
      }
    }
    fail("an integer too large for 64 bits");
  }
  unsigned char byte() {
    if (pos_ >= s_.size()) fail("the record ends early");
    return static_cast<unsigned char>(s_[pos_++]);
  }
  // A list length, checked against the bytes left (each item takes `item_bytes` at least), so
  // a damaged length cannot ask for more memory than the record could hold.
  std::size_t count(std::size_t item_bytes = 1) {
    const std::uint64_t n = varint();
    if (n > (s_.size() - pos_) / item_bytes) {
      fail("a list of " + std::to_string(n) + " items in a shorter record");
    }
    return static_cast<std::size_t>(n);
  }
  void finish() const {
    if (pos_ != s_.size()) {
      throw DecodeError(std::to_string(s_.size() - pos_) + " bytes left over after the record");
    }
  }

  void get(std::uint64_t& v) { v = varint(); }
  void get(std::uint32_t& v) {
    const std::uint64_t u = varint();
    if (u > 0xFFFFFFFFu) fail("a value above 2^32 - 1");
    v = static_cast<std::uint32_t>(u);
  }
  void get(int& v) {
    const std::uint64_t u = varint();
    if (u > 0xFFFFFFFFu) fail("a value out of the range of a 32-bit integer");
    const auto z = static_cast<std::uint32_t>(u);
    v = static_cast<int>((z >> 1) ^ (~(z & 1) + 1));
  }
  void get(std::int8_t& v) { v = static_cast<std::int8_t>(byte()); }
  void get(bool& b) {
    const unsigned char c = byte();
    if (c > 1) fail("a boolean byte " + std::to_string(c) + " (expected 0 or 1)");
    b = c == 1;
  }
  void get(TreeEvent::Kind& k) {
    const unsigned char c = byte();
    if (c > static_cast<unsigned char>(TreeEvent::Kind::kInvalidEdge)) {
      fail("tree kind " + std::to_string(c) + " (expected 0 to 3)");
    }
    k = static_cast<TreeEvent::Kind>(c);
  }
  void get(double& x) {
    if (s_.size() - pos_ < 8) fail("the record ends early");
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) {
      bits |= std::uint64_t(static_cast<unsigned char>(s_[pos_ + i])) << (8 * i);
    }
    pos_ += 8;
    std::memcpy(&x, &bits, sizeof x);
  }
  void get(std::string& s) {
    const std::size_t n = count();
    s.assign(s_.data() + pos_, n);
    pos_ += n;
  }
  template <class T>
  void get(std::vector<T>& values) {
    values.resize(count(std::is_same_v<T, double> ? 8 : 1));
    if constexpr (std::is_same_v<T, double> && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) {
      // count() checked that the bytes are there; get(double) would read them one by one.
      if (!values.empty()) {
        std::memcpy(values.data(), s_.data() + pos_, values.size() * sizeof(double));
        pos_ += values.size() * sizeof(double);
      }
    } else {
      for (auto& v : values) get(v);
    }
  }
  void get(std::vector<std::pair<std::string, std::string>>& params) {
    params.resize(count());
    for (auto& [name, value] : params) {
      get(name);
      get(value);
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw DecodeError("field '" + std::string(name_) + "': " + what);
  }

 private:
  std::string_view s_;
  std::size_t pos_ = 0;
  const char* name_ = "type";
};

// Decodes into the event `event` already holds when it is of `type` (every field is
// overwritten, and its lists keep their memory: most of a reader's malloc/free otherwise), else
// into a new one.
template <std::size_t I = 0, class F>
bool decodeEventOfType(EventType type, Event& event, F&& f) {
  if constexpr (I < std::variant_size_v<Event>) {
    if (static_cast<std::size_t>(type) == I + 1) {
      f(event.index() == I ? std::get<I>(event) : event.template emplace<I>());
      return true;
    }
    return decodeEventOfType<I + 1>(type, event, std::forward<F>(f));
  } else {
    return false;
  }
}

EventType readType(BinaryCursor& c) {
  const unsigned char t = c.byte();
  if (t >= kEventTypeCount) throw DecodeError("unknown record type byte " + std::to_string(t));
  return static_cast<EventType>(t);
}

}  // namespace

void appendBinary(std::string& out, const Header& header) {
  appendFrame(out, [&] {
    BinaryEmitter b(out, true);
    b.put(static_cast<std::int8_t>(EventType::kHeader));
    describe(b, header);
    b.finish();
  });
}

void appendBinary(std::string& out, std::uint64_t seq, const BatchEvent& e,
                  const EncodeOptions& o) {
  appendEvent(out, seq, e, o);
}
void appendBinary(std::string& out, std::uint64_t seq, const QueryEvent& e,
                  const EncodeOptions& o) {
  appendEvent(out, seq, e, o);
}
void appendBinary(std::string& out, std::uint64_t seq, const TreeEvent& e, const EncodeOptions& o) {
  appendEvent(out, seq, e, o);
}
void appendBinary(std::string& out, std::uint64_t seq, const SolutionEvent& e,
                  const EncodeOptions& o) {
  appendEvent(out, seq, e, o);
}
void appendBinary(std::string& out, std::uint64_t seq, const EndEvent& e, const EncodeOptions& o) {
  appendEvent(out, seq, e, o);
}
void appendBinary(std::string& out, const Record& r, const EncodeOptions& o) {
  std::visit([&](const auto& e) { appendEvent(out, r.seq, e, o); }, r.event);
}

FrameHeader readFrameHeader(const char* bytes) {
  return {getU32(bytes), getU32(bytes + 4)};
}

std::uint32_t frameChecksum(std::string_view body) {
  // The CRC-32 of zlib and PNG; libdeflate's runs several times faster than zlib's (it uses
  // the CPU's carry-less multiply), which a full trace's writing and reading both feel.
  return libdeflate_crc32(0, body.data(), body.size());
}

std::optional<std::size_t> wholeFrameWithin(std::string_view bytes, std::uint64_t seq) {
  for (std::size_t at = 1; at + kFrameHeaderSize < bytes.size(); ++at) {
    const std::uint8_t type = static_cast<std::uint8_t>(bytes[at + kFrameHeaderSize]);
    if (type == 0 || type >= kEventTypeCount) continue;  // cheap: most offsets end here
    const FrameHeader h = readFrameHeader(bytes.data() + at);
    if (h.body_size == 0 || h.body_size > bytes.size() - at - kFrameHeaderSize) continue;
    const std::string_view body = bytes.substr(at + kFrameHeaderSize, h.body_size);
    try {
      if (peekBinary(body).seq != seq) continue;
    } catch (const DecodeError&) {
      continue;
    }
    if (frameChecksum(body) == h.checksum) return at;
  }
  return std::nullopt;
}

Header decodeBinaryHeader(std::string_view body) {
  BinaryCursor c(body);
  if (readType(c) != EventType::kHeader) {
    throw DecodeError("the first record is not a fdit trace header");
  }
  Header h;
  c.field("schema", h.schema);
  if (h.schema != kSchema) {
    throw SchemaError("schema '" + h.schema + "' is not supported; this build reads '" + kSchema +
                      "'");
  }
  // Reads the schema again as part of the whole header, from the start.
  BinaryCursor all(body);
  readType(all);
  describe(all, h);
  all.finish();
  return h;
}

void decodeBinary(std::string_view body, Record& out) {
  BinaryCursor c(body);
  const EventType type = readType(c);
  c.field("seq", out.seq);
  if (!decodeEventOfType(type, out.event, [&c](auto& e) { describe(c, e); })) {
    throw DecodeError("a second header record");
  }
  c.finish();
}

RecordKey peekBinary(std::string_view body) {
  BinaryCursor c(body);
  RecordKey k;
  k.type = readType(c);
  if (k.type == EventType::kHeader) throw DecodeError("a second header record");
  c.field("seq", k.seq);
  c.field("iteration", k.iteration);
  c.field("batch", k.batch);
  if (k.type == EventType::kQuery) c.field("query", k.query);
  return k;
}

}  // namespace fdit::trace
