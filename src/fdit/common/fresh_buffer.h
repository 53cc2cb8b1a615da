#pragma once

// A large scratch buffer of bytes, not zeroed by us and with its pages in place from the start:
// anonymous memory mapped with MAP_POPULATE, so the kernel provides every page in one call
// instead of one page fault each on first touch. On this project's VMs a page fault costs a
// few microseconds (paravirtualised interrupts), and a render of a big trace touched some
// 10,000 fresh pages for its index file, its Cairo surface and its PNG scanlines: a fifth of
// its time. Falls back to operator new[] where mmap is refused.

#include <cstddef>
#include <memory>

namespace fdit {

class FreshBuffer {
 public:
  FreshBuffer() = default;
  explicit FreshBuffer(std::size_t size);
  ~FreshBuffer();
  FreshBuffer(FreshBuffer&& o) noexcept;
  FreshBuffer& operator=(FreshBuffer&& o) noexcept;
  FreshBuffer(const FreshBuffer&) = delete;
  FreshBuffer& operator=(const FreshBuffer&) = delete;

  unsigned char* data() { return data_; }
  const unsigned char* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  void release();

  unsigned char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
};

}  // namespace fdit
