#include "fdit/common/content_hash.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include "fdit/common/input_error.h"

namespace fdit {
namespace {

constexpr std::uint64_t kOffset = 0xcbf29ce484222325ULL;

std::uint64_t fnv1a(std::uint64_t h, std::string_view bytes) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

std::string contentHash(std::string_view bytes) {
  return hex(fnv1a(kOffset, bytes));
}

std::string fileContentHash(const std::string& path, const std::string& what) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError({path}, "cannot read " + what + ": " + std::strerror(errno));
  std::uint64_t h = kOffset;
  char buf[1 << 16];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, f.get())) {
    h = fnv1a(h, std::string_view(buf, n));
  }
  if (std::ferror(f.get())) {
    throw InputError({path}, "cannot read " + what + ": " + std::strerror(errno));
  }
  return hex(h);
}

}  // namespace fdit
