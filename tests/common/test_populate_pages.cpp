// populatePages puts a range's pages in place before they are written (one call instead of a
// page fault each) and leaves what they hold alone; populateRoom does it for a vector's room.

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <numeric>
#include <vector>

#include "fdit/common/populate_pages.h"

namespace fdit {
namespace {

std::size_t pageSize() {
  return static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

// Which of `pages` pages from `p` are resident.
std::vector<bool> resident(void* p, std::size_t pages) {
  std::vector<unsigned char> in(pages);
  EXPECT_EQ(mincore(p, pages * pageSize(), in.data()), 0) << std::strerror(errno);
  std::vector<bool> out(pages);
  for (std::size_t i = 0; i < pages; ++i) out[i] = (in[i] & 1) != 0;
  return out;
}

// A fresh anonymous mapping of `pages` pages, none touched; skips the test where the kernel
// cannot populate (before Linux 5.14), as populatePages then does nothing.
class FreshPages : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef MADV_POPULATE_WRITE
    GTEST_SKIP() << "no MADV_POPULATE_WRITE in this system's headers";
#else
    map_ = static_cast<unsigned char*>(mmap(nullptr, kPages * pageSize(), PROT_READ | PROT_WRITE,
                                            MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
    ASSERT_NE(map_, MAP_FAILED);
    void* probe =
        mmap(nullptr, pageSize(), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    ASSERT_NE(probe, MAP_FAILED);
    const bool works = madvise(probe, pageSize(), MADV_POPULATE_WRITE) == 0;
    munmap(probe, pageSize());
    if (!works) GTEST_SKIP() << "this kernel cannot populate pages (MADV_POPULATE_WRITE)";
#endif
  }
  void TearDown() override {
    if (map_ != nullptr && map_ != MAP_FAILED) munmap(map_, kPages * pageSize());
  }
  static constexpr std::size_t kPages = 64;
  unsigned char* map_ = nullptr;
};

TEST_F(FreshPages, ThePagesOfTheRangeAndOnlyThoseArePutInPlace) {
  for (bool in : resident(map_, kPages)) ASSERT_FALSE(in);
  // From the middle of page 3 to the middle of page 40: pages 3 .. 40 hold a byte of it.
  populatePages(map_ + 3 * pageSize() + 100, 37 * pageSize());
  const std::vector<bool> in = resident(map_, kPages);
  for (std::size_t i = 0; i < kPages; ++i) {
    EXPECT_EQ(in[i], i >= 3 && i <= 40) << "page " << i;
  }
  for (std::size_t i = 0; i < kPages * pageSize(); ++i) ASSERT_EQ(map_[i], 0) << i;
}

TEST_F(FreshPages, AFewPagesAreLeftToFaultInAndNothingIsAskedOfNull) {
  populatePages(map_, 2 * pageSize());
  populatePages(nullptr, 100 * pageSize());
  for (bool in : resident(map_, kPages)) EXPECT_FALSE(in);
}

TEST(PopulateRoom, LeavesAVectorsElementsAsTheyAre) {
  std::vector<int> v(1000);
  std::iota(v.begin(), v.end(), 7);
  v.reserve(1 << 20);
  populateRoom(v, 1 << 22);  // more than the room: capped at the capacity
  populateRoom(v, 0);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(v[static_cast<std::size_t>(i)], i + 7);
  v.resize(v.capacity(), 1);  // the room is writable
  EXPECT_EQ(v.back(), 1);
}

}  // namespace
}  // namespace fdit
