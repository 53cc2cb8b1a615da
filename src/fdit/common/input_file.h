#pragma once

// Opening a file a user names as an input (README, "Limits and safety"): only a regular file is
// read. A folder, a FIFO, a device or a socket is refused with one line that says what it is,
// and opening never waits: a FIFO nobody writes to would block open() and read() for ever, and
// a device such as /dev/zero never ends.

#include <sys/types.h>

#include <cstdio>
#include <memory>
#include <string>

namespace fdit {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using FileHandle = std::unique_ptr<std::FILE, FileCloser>;

// "a folder", "a FIFO", "a character device", "a block device", "a socket", or "not a regular
// file" for any other kind; "" for a regular file. `mode` is a stat() st_mode.
std::string specialFileKind(mode_t mode);

// Opens `path` for reading (binary) when it is a regular file, through symbolic links. Throws
// InputError naming the file when it does not exist, cannot be opened, or is of another kind:
// "cannot read the scene file: it is a FIFO, not a regular file". `what` names the file in
// messages ("the scene file", "the trace").
FileHandle openInputFile(const std::string& path, const std::string& what);

}  // namespace fdit
