#pragma once

// One writer per output folder. Two `fdit gallery` runs into one --out would plan the same
// traces, stamp them and rewrite one index.html at once; the second is refused instead, with a
// message naming the folder and the process that holds it. The lock is an flock(2) on a file
// in the folder, so the kernel releases it when its holder ends, however it ends.

#include <string>

namespace fdit {

class FolderLock {
 public:
  // Takes the lock of `dir` (which must exist) for `what` ("fdit gallery"). Throws UsageError
  // when another process holds it ("... is already writing into DIR (process 123); wait for it
  // or give another folder") or when the lock file cannot be made.
  FolderLock(const std::string& dir, const std::string& what);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  // The lock file's name in every folder.
  static constexpr const char* kFileName = ".fdit-lock";

 private:
  int fd_ = -1;
};

}  // namespace fdit
