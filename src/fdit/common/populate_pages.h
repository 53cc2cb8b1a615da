#pragma once

// Puts the memory pages under a range in place in one system call (madvise
// MADV_POPULATE_WRITE), for memory about to be written for the first time: on this project's
// VMs a page fault costs several microseconds (paravirtualised interrupts), and a replay of a
// big run's end, its frame and its dot layers fill thousands of fresh pages one fault each.
// FreshBuffer does the same for a buffer of its own; this is for memory a std::vector already
// holds (its reserved room). The contents are left as they are. Where the kernel or platform
// has no such call (Linux before 5.14, the browser build) it does nothing, and the pages fault
// in as before.

#include <cstddef>
#include <vector>

namespace fdit {

// Every page that holds a byte of [begin, begin + bytes).
void populatePages(const void* begin, std::size_t bytes);

// The pages of `v`'s room for its next `count` elements (as far as its capacity reaches), to
// be filled by push_back or insert without regrowing.
template <class T, class A>
void populateRoom(const std::vector<T, A>& v, std::size_t count) {
  const std::size_t room = v.capacity() - v.size();
  if (count > room) count = room;
  if (count > 0) populatePages(v.data() + v.size(), count * sizeof(T));
}

}  // namespace fdit
