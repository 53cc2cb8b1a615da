#pragma once

// The resource limits of README "Limits": what one input may cost before fdit refuses it with
// a message that says the limit and how to raise it. Each limit has a default and an
// environment variable that replaces it (FDIT_MAX_INPUT_BYTES=67108864 fdit scene check ...).

#include <cstdint>
#include <string>

namespace fdit {

enum class Limit {
  kInputBytes,      // a scene file, a URDF, a gallery recipe, a path file: bytes read
  kSceneBoxes,      // obstacles of one scene, after its generators ran
  kRecordBytes,     // one trace record (a JSON line, a binary frame), as decoded
  kTraceExpansion,  // decompressed bytes a compressed trace may hold per byte of its file
  kRunsBytes,       // a benchmark runs file or OMPL log: bytes read
  kImageBytes,      // the pixel buffers of one image being drawn (--size x --dpi, --supersample)
};

// The limit's value: its environment variable's when set (a whole number from 1; anything else
// is a UsageError naming the variable), else the default.
std::uint64_t limitValue(Limit limit);

// "the limit of 4 MiB for a scene, URDF, recipe or path file (FDIT_MAX_INPUT_BYTES=<bytes>
// raises it)".
std::string describeLimit(Limit limit);

// 4194304 -> "4 MiB", 1536 -> "1.5 KiB", 17 -> "17 bytes".
std::string formatBytes(std::uint64_t bytes);

// The file `path` as text, at most limitValue(limit) bytes of it. Throws InputError naming the
// file when it cannot be read, is not a regular file (openInputFile: a folder, a FIFO, a
// device), or holds more than the limit. `what` names it in messages ("the scene file").
std::string readBoundedFile(const std::string& path, const std::string& what,
                            Limit limit = Limit::kInputBytes);

}  // namespace fdit
