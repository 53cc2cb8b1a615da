#include "fdit/common/fresh_buffer.h"

#include <sys/mman.h>

#include <new>
#include <utility>

namespace fdit {

FreshBuffer::FreshBuffer(std::size_t size) : size_(size) {
  if (size == 0) return;
  int flags = MAP_PRIVATE | MAP_ANONYMOUS;
#ifdef MAP_POPULATE
  flags |= MAP_POPULATE;
#endif
  void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, flags, -1, 0);
  if (p != MAP_FAILED) {
    data_ = static_cast<unsigned char*>(p);
    mapped_ = true;
  } else {
    data_ = new unsigned char[size];  // not value-initialised
  }
}

FreshBuffer::~FreshBuffer() {
  release();
}

FreshBuffer::FreshBuffer(FreshBuffer&& o) noexcept
    : data_(std::exchange(o.data_, nullptr)),
      size_(std::exchange(o.size_, 0)),
      mapped_(std::exchange(o.mapped_, false)) {}

FreshBuffer& FreshBuffer::operator=(FreshBuffer&& o) noexcept {
  if (this != &o) {
    release();
    data_ = std::exchange(o.data_, nullptr);
    size_ = std::exchange(o.size_, 0);
    mapped_ = std::exchange(o.mapped_, false);
  }
  return *this;
}

void FreshBuffer::release() {
  if (!data_) return;
  if (mapped_) {
    ::munmap(data_, size_);
  } else {
    delete[] data_;
  }
  data_ = nullptr;
}

}  // namespace fdit
