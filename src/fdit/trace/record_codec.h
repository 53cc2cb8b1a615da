#pragma once

// What the two record encodings (JSON Lines, fdit binary) share: the options an encoder takes,
// the identifying fields an indexer reads without decoding a record, and the error a decoder
// throws. The place (file, byte, line) is added by the reader, which knows it.

#include <cstdint>
#include <stdexcept>

#include "fdit/trace/records/events.h"

namespace fdit::trace {

enum class Encoding : std::uint8_t { kJsonLines, kBinary };

struct EncodeOptions {
  bool charges = true;  // false: the "summary" detail level, every step's charge list empty
};

// The fields every event record begins with (schema.h), enough to index a trace.
struct RecordKey {
  EventType type = EventType::kHeader;
  std::uint64_t seq = 0;
  std::uint64_t iteration = 0;
  std::uint32_t batch = 0;
  std::uint64_t query = 0;  // query records only
};

// A record that does not decode: says what is wrong with it, not where it is.
class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A header whose schema this build does not read (distinct so callers can say so plainly).
class SchemaError : public DecodeError {
 public:
  using DecodeError::DecodeError;
};

constexpr const char* kSchema = "fdit-trace/1";

}  // namespace fdit::trace
