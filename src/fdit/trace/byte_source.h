#pragma once

// The decoded bytes of a trace file, plain or zstd-compressed (detected from its first bytes),
// read front to back and restartable at the start of any zstd frame (any byte of a plain file).
// The writer ends a zstd frame at every flush, so a reader can start decompressing near any
// record of a long trace, and a file cut inside a frame still gives up what it decoded.

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace fdit::trace {

// Where decompression can begin: a frame's first byte in the file, and the offset of its first
// decoded byte in the whole decoded stream. Plain files restart anywhere (both equal).
struct RestartPoint {
  std::uint64_t file_offset = 0;
  std::uint64_t decoded_offset = 0;
};

class ByteSource {
 public:
  // Throws InputError when the file cannot be opened.
  static std::unique_ptr<ByteSource> open(const std::string& path);
  virtual ~ByteSource();

  // Up to `max` decoded bytes into dst; 0 at the end of the input. Corrupt compressed data
  // throws InputError naming the frame's byte offset.
  virtual std::size_t read(char* dst, std::size_t max) = 0;
  // The next read() returns the bytes from `at` on.
  virtual void seek(const RestartPoint& at) = 0;
  virtual bool compressed() const = 0;
  // The latest restart point at or before decoded offset `offset`, among those seen so far.
  virtual RestartPoint restartPointFor(std::uint64_t offset) const = 0;
  // Every restart point seen so far (compressed: each frame's start; plain: empty).
  virtual const std::vector<RestartPoint>& frames() const = 0;
  // True when the input ended inside a compressed frame (the file was cut short).
  virtual bool endedInsideFrame() const = 0;

  const std::string& path() const { return path_; }
  std::uint64_t fileSize() const { return file_size_; }

 protected:
  ByteSource(std::string path, std::FILE* file, std::uint64_t size);
  std::string path_;
  std::FILE* file_;
  std::uint64_t file_size_;
};

}  // namespace fdit::trace
