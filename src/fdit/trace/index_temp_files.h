#pragma once

// The temporary files an index is written through (TRACE.fdidx.tmp-PID, index_file.h): a
// writer killed between creating one and renaming it over TRACE.fdidx (SIGKILL, a crash, the
// machine going down) leaves it behind, and nothing else would ever remove it. Every index
// write first removes the ones that are stale:
//
// - its PID names no process on this machine (kill(PID, 0) says ESRCH): its writer is gone;
// - or it was last modified kStaleTempSeconds or more ago, whatever its PID: a write takes
//   well under a second, so an old one is a dead writer's whose PID was reused since (or a
//   writer stopped that long, whose rename then fails and whose index stays in memory).
//
// A temporary file of a live writer (this process's own included) that is younger than that
// is never touched; nor is anything that is not a regular file named exactly
// TRACE.fdidx.tmp-DIGITS. Removal is best effort: a failure is ignored (a cache).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fdit::trace {

constexpr std::int64_t kStaleTempSeconds = 3600;

// "TRACE.fdidx.tmp-PID" for this process.
std::string indexTempPathFor(const std::string& index_path);

// The PID in `name` when it is `index_name` + ".tmp-" + decimal digits (no sign, no leading
// zero), nullopt otherwise.
std::optional<long> indexTempPid(std::string_view name, std::string_view index_name);

// Removes the stale temporary files of `index_path` (see above), given the time now in ns
// since the epoch; returns how many it removed.
int removeStaleIndexTemps(const std::string& index_path, std::int64_t now_ns);

}  // namespace fdit::trace
