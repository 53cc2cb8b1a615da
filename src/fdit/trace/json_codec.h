#pragma once

// The JSON Lines encoding: one JSON object per line, keys in schema.h order, doubles in their
// shortest form that reads back exactly, non-finite doubles as the strings "Infinity",
// "-Infinity" and "NaN". The same records always give the same bytes.

#include <string>
#include <string_view>

#include "fdit/trace/record_codec.h"

namespace fdit::trace {

// Each appends one line, '\n' included.
void appendJson(std::string& out, const Header& header);
void appendJson(std::string& out, std::uint64_t seq, const BatchEvent& e, const EncodeOptions& o);
void appendJson(std::string& out, std::uint64_t seq, const QueryEvent& e, const EncodeOptions& o);
void appendJson(std::string& out, std::uint64_t seq, const TreeEvent& e, const EncodeOptions& o);
void appendJson(std::string& out, std::uint64_t seq, const SolutionEvent& e,
                const EncodeOptions& o);
void appendJson(std::string& out, std::uint64_t seq, const EndEvent& e, const EncodeOptions& o);
void appendJson(std::string& out, const Record& r, const EncodeOptions& o);

// One refinement step as a JSON object (no newline) with the query's identifying fields first;
// what `fdit trace query --step` prints.
std::string stepJson(const QueryEvent& q, std::uint64_t seq, std::size_t step_index);

// Decoding takes a line without its '\n'; any problem throws DecodeError (SchemaError for a
// header of another schema).
Header decodeJsonHeader(std::string_view line);
void decodeJson(std::string_view line, Record& out);
// The identifying fields, read from the canonical prefix this writer produces (falls back to a
// full parse for lines written otherwise).
RecordKey peekJson(std::string_view line);

}  // namespace fdit::trace
