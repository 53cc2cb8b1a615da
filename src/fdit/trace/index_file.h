#pragma once

// TRACE.fdidx: a trace's index (trace_index.h) kept beside it so that a later open jumps
// straight to the moment it wants instead of scanning the whole trace again.
//
// The file starts with a fingerprint of the trace it was built from: its size, its
// modification time to the nanosecond and CRC-32s of its first and last 64 KiB. An index is
// used only when every part still matches and its own CRC-32 is right; a stale, foreign,
// damaged or older-format index is ignored (quietly: it is a cache) and built again.
//
// An index is written only for a trace last modified at least kSettleSeconds ago. A trace
// rewritten within the file system's timestamp granularity of the index being built could
// otherwise keep its modification time; a still-young trace is indexed in memory only
// (git's "racily clean" index entries are the same problem). The write goes to a temporary
// file renamed over TRACE.fdidx, so readers never see half an index, and any failure (a
// read-only folder, a full disk) leaves the index in memory only: a read never fails for it.
// A writer killed before its rename leaves only its temporary file, which a later write
// removes once it is stale (index_temp_files.h).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "fdit/trace/trace_index.h"

namespace fdit::trace {

constexpr int kSettleSeconds = 2;

// What identifies one version of a trace file's bytes.
struct TraceFingerprint {
  std::uint64_t size = 0;
  std::int64_t mtime_ns = 0;
  std::uint32_t head_crc = 0;  // CRC-32 of the first 64 KiB (or the whole file)
  std::uint32_t tail_crc = 0;  // CRC-32 of the last 64 KiB (or the whole file)
  bool operator==(const TraceFingerprint& o) const {
    return size == o.size && mtime_ns == o.mtime_ns && head_crc == o.head_crc &&
           tail_crc == o.tail_crc;
  }
};

std::string indexPathFor(const std::string& trace_path);
// nullopt when the file cannot be read.
std::optional<TraceFingerprint> fingerprintOf(const std::string& trace_path);

// The bytes of an index file, and back: nullopt for anything that is not an intact index of
// this format built from a trace with fingerprint `expected`.
std::string encodeIndex(const TraceIndex& index, const TraceFingerprint& of);
std::optional<TraceIndex> decodeIndex(std::string_view bytes, const TraceFingerprint& expected);

// The index of `trace_path` from its .fdidx file when that still fits the trace; nullopt
// otherwise (missing, stale, damaged, unreadable).
std::optional<TraceIndex> loadIndexFile(const std::string& trace_path);
// Writes the .fdidx file if the trace has settled (see above); true when written. Never throws
// for a file that cannot be written.
bool saveIndexFile(const std::string& trace_path, const TraceIndex& index);

// For tests: called by saveIndexFile when half of the index's bytes are in its temporary file
// and before the rest (a test's child kills itself there: an interrupted write). nullptr: none.
using IndexWriteHook = void (*)();
void setIndexWriteHookForTesting(IndexWriteHook hook);

}  // namespace fdit::trace
