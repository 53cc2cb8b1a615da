#include "fdit/common/limits.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "fdit/common/input_error.h"
#include "fdit/common/input_file.h"
#include "fdit/common/usage_error.h"
#include "fdit/common/value_text.h"

namespace fdit {
namespace {

struct LimitInfo {
  const char* env;
  std::uint64_t value;  // the default
  bool bytes;           // shown as a size
  const char* what;     // what the limit is of
  const char* unit;     // what the variable counts
};

constexpr LimitInfo kInfo[] = {
    {"FDIT_MAX_INPUT_BYTES", std::uint64_t(4) << 20, true, "for a scene, URDF, recipe or path file",
     "bytes"},
    {"FDIT_MAX_SCENE_BOXES", 10000, false, "obstacle boxes in a scene", "boxes"},
    {"FDIT_MAX_RECORD_BYTES", std::uint64_t(16) << 20, true, "for one trace record", "bytes"},
    {"FDIT_MAX_TRACE_EXPANSION", 100, false,
     "times its file's size that a compressed trace may decompress to (beyond 64 MiB)", "times"},
    {"FDIT_MAX_RUNS_BYTES", std::uint64_t(1) << 30, true, "for a benchmark runs file or OMPL log",
     "bytes"},
    {"FDIT_MAX_IMAGE_BYTES", std::uint64_t(1) << 30, true, "for the pixels of one image in memory",
     "bytes"},
};
constexpr int kLimitCount = sizeof kInfo / sizeof kInfo[0];

}  // namespace

std::uint64_t limitValue(Limit limit) {
  static std::once_flag once;
  static std::uint64_t values[kLimitCount];
  static std::string bad;
  std::call_once(once, [] {
    for (int i = 0; i < kLimitCount; ++i) {
      values[i] = kInfo[i].value;
      if (const char* text = std::getenv(kInfo[i].env)) {
        try {
          values[i] = readCount(kInfo[i].env, text, 1, std::uint64_t(1) << 62);
        } catch (const std::invalid_argument& e) {
          if (bad.empty()) bad = std::string("environment: ") + e.what();
        }
      }
    }
  });
  if (!bad.empty()) throw UsageError(bad);
  return values[static_cast<int>(limit)];
}

std::string formatBytes(std::uint64_t bytes) {
  static const char* const kUnits[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  if (bytes < 1024) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
  double v = static_cast<double>(bytes);
  int u = -1;
  while (v >= 1024 && u < 5) {
    v /= 1024;
    ++u;
  }
  char buf[32];
  const bool whole = v == static_cast<double>(static_cast<std::uint64_t>(v));
  std::snprintf(buf, sizeof buf, whole ? "%.0f %s" : "%.1f %s", v, kUnits[u]);
  return buf;
}

std::string describeLimit(Limit limit) {
  const LimitInfo& l = kInfo[static_cast<int>(limit)];
  const std::uint64_t v = limitValue(limit);
  return std::string("the limit of ") + (l.bytes ? formatBytes(v) : std::to_string(v)) + " " +
         l.what + " (" + l.env + "=<" + l.unit + "> raises it)";
}

std::string readBoundedFile(const std::string& path, const std::string& what, Limit limit) {
  const FileHandle f = openInputFile(path, what);
  const std::uint64_t max = limitValue(limit);
  std::string text;
  char buf[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, f.get());
    if (n == 0) break;
    if (text.size() + n > max) {
      throw InputError({path}, what + " is larger than " + describeLimit(limit));
    }
    text.append(buf, n);
  }
  if (std::ferror(f.get())) {
    throw InputError({path}, "cannot read " + what + ": " + std::strerror(errno));
  }
  return text;
}

}  // namespace fdit
