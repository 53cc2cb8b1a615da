#include "fdit/common/populate_pages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace fdit {

void populatePages(const void* begin, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  // Below a few pages a fault or two is as cheap as the call.
  static const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  if (begin == nullptr || bytes < 4 * page) return;
  // Rounded out to whole pages: each one holds a byte of the range, so it is mapped.
  const std::uintptr_t from = reinterpret_cast<std::uintptr_t>(begin) & ~(page - 1);
  const std::uintptr_t to =
      (reinterpret_cast<std::uintptr_t>(begin) + bytes + page - 1) & ~(page - 1);
  // A refusal (an older kernel: EINVAL) leaves the pages to fault in when written.
  (void)madvise(reinterpret_cast<void*>(from), to - from, MADV_POPULATE_WRITE);
#else
  (void)begin;
  (void)bytes;
#endif
}

}  // namespace fdit
