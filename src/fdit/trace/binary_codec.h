#pragma once

// The fdit binary encoding: an 8-byte magic, then one frame per record,
//   u32 body length | u32 CRC-32 of the body | body (both little-endian),
// the body being a type byte and the record's fields in schema.h order (unsigned integers as
// LEB128 varints, doubles as 8 IEEE-754 bytes, strings and lists length-prefixed). Exact for
// every double, about a third of the JSON size, and a damaged frame fails its checksum.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "fdit/trace/record_codec.h"

namespace fdit::trace {

inline constexpr std::string_view kBinaryMagic{
    "\x89"
    "FDT\r\n\x1a\n",
    8};
constexpr std::size_t kFrameHeaderSize = 8;
constexpr std::uint32_t kMaxFrameBody = 1u << 28;  // larger lengths are taken as damage

void appendBinary(std::string& out, const Header& header);
void appendBinary(std::string& out, std::uint64_t seq, const BatchEvent& e, const EncodeOptions& o);
void appendBinary(std::string& out, std::uint64_t seq, const QueryEvent& e, const EncodeOptions& o);
void appendBinary(std::string& out, std::uint64_t seq, const TreeEvent& e, const EncodeOptions& o);
void appendBinary(std::string& out, std::uint64_t seq, const SolutionEvent& e,
                  const EncodeOptions& o);
void appendBinary(std::string& out, std::uint64_t seq, const EndEvent& e, const EncodeOptions& o);
void appendBinary(std::string& out, const Record& r, const EncodeOptions& o);

// A frame's header fields; `body_size` is checked against kMaxFrameBody by the caller.
struct FrameHeader {
  std::uint32_t body_size = 0;
  std::uint32_t checksum = 0;
};
FrameHeader readFrameHeader(const char* bytes);  // kFrameHeaderSize bytes
std::uint32_t frameChecksum(std::string_view body);

// Where, after its first byte, `bytes` holds a whole frame of record `seq` whose checksum
// matches: what tells a damaged frame length from a file cut short. A cut file ends inside its
// last frame; a frame that claims more bytes than the file has, with a whole later record
// inside those bytes, has had its length damaged.
std::optional<std::size_t> wholeFrameWithin(std::string_view bytes, std::uint64_t seq);

// Decoding a body whose checksum matched; problems throw DecodeError / SchemaError.
Header decodeBinaryHeader(std::string_view body);
void decodeBinary(std::string_view body, Record& out);
RecordKey peekBinary(std::string_view body);

}  // namespace fdit::trace
