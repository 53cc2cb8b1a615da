#include "fdit/trace/byte_source.h"

#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "fdit/common/input_error.h"
#include "fdit/common/input_file.h"
#include "fdit/common/limits.h"

namespace fdit::trace {
namespace {

constexpr unsigned char kZstdMagic[4] = {0x28, 0xB5, 0x2F, 0xFD};

void seekFile(std::FILE* f, std::uint64_t offset, const std::string& path) {
  if (std::fseek(f, static_cast<long>(offset), SEEK_SET) != 0) {
    throw InputError({path},
                     "cannot seek to byte " + std::to_string(offset) + ": " + std::strerror(errno));
  }
}

std::size_t readFile(std::FILE* f, char* dst, std::size_t max, const std::string& path) {
  const std::size_t n = std::fread(dst, 1, max, f);
  if (n < max && std::ferror(f)) {
    throw InputError({path}, std::string("read error: ") + std::strerror(errno));
  }
  return n;
}

class PlainSource : public ByteSource {
 public:
  PlainSource(std::string path, std::FILE* file, std::uint64_t size)
      : ByteSource(std::move(path), file, size) {}

  std::size_t read(char* dst, std::size_t max) override { return readFile(file_, dst, max, path_); }
  void seek(const RestartPoint& at) override { seekFile(file_, at.decoded_offset, path_); }
  bool compressed() const override { return false; }
  RestartPoint restartPointFor(std::uint64_t offset) const override { return {offset, offset}; }
  const std::vector<RestartPoint>& frames() const override { return none_; }
  bool endedInsideFrame() const override { return false; }

 private:
  std::vector<RestartPoint> none_;
};

class ZstdSource : public ByteSource {
 public:
  ZstdSource(std::string path, std::FILE* file, std::uint64_t size)
      : ByteSource(std::move(path), file, size),
        dctx_(ZSTD_createDCtx()),
        in_buf_(ZSTD_DStreamInSize()),
        max_decoded_(decodedLimit(size)) {
    if (!dctx_) throw std::bad_alloc();
  }
  ~ZstdSource() override { ZSTD_freeDCtx(dctx_); }

  std::size_t read(char* dst, std::size_t max) override {
    ZSTD_outBuffer out{dst, max, 0};
    while (out.pos < out.size) {
      if (in_.pos == in_.size && !refill()) break;
      if (between_frames_) {
        // The next input byte begins a frame: a place decompression can restart.
        const RestartPoint p{in_file_offset_ + in_.pos, decoded_ + out.pos};
        if (frames_.empty() || p.file_offset > frames_.back().file_offset) frames_.push_back(p);
        frame_start_ = p.file_offset;
      }
      const std::size_t r = ZSTD_decompressStream(dctx_, &out, &in_);
      if (ZSTD_isError(r)) {
        throw InputError({path_}, "compressed data of the frame at byte " +
                                      std::to_string(frame_start_) +
                                      " is corrupt: " + ZSTD_getErrorName(r));
      }
      between_frames_ = r == 0;
    }
    decoded_ += out.pos;
    if (decoded_ > max_decoded_) {
      throw InputError({path_}, "decompresses to more than " + formatBytes(max_decoded_) +
                                    " from a file of " + formatBytes(file_size_) + ", above " +
                                    describeLimit(Limit::kTraceExpansion));
    }
    return out.pos;
  }

  void seek(const RestartPoint& at) override {
    seekFile(file_, at.file_offset, path_);
    ZSTD_DCtx_reset(dctx_, ZSTD_reset_session_only);
    in_ = ZSTD_inBuffer{in_buf_.data(), 0, 0};
    in_file_offset_ = at.file_offset;
    decoded_ = at.decoded_offset;
    between_frames_ = true;
    eof_ = false;
  }

  bool compressed() const override { return true; }

  RestartPoint restartPointFor(std::uint64_t offset) const override {
    auto it = std::upper_bound(
        frames_.begin(), frames_.end(), offset,
        [](std::uint64_t o, const RestartPoint& p) { return o < p.decoded_offset; });
    return it == frames_.begin() ? RestartPoint{} : *std::prev(it);
  }
  const std::vector<RestartPoint>& frames() const override { return frames_; }
  bool endedInsideFrame() const override { return eof_ && !between_frames_; }

 private:
  bool refill() {
    if (eof_) return false;
    in_file_offset_ += in_.size;
    const std::size_t n = readFile(file_, in_buf_.data(), in_buf_.size(), path_);
    in_ = ZSTD_inBuffer{in_buf_.data(), n, 0};
    if (n == 0) eof_ = true;
    return n > 0;
  }

  // Traces fdit writes compress 2-7 times (random doubles); a zstd bomb expands thousands of
  // times. The limit holds from 64 MiB of decoded data on.
  static std::uint64_t decodedLimit(std::uint64_t file_size) {
    const std::uint64_t ratio = limitValue(Limit::kTraceExpansion);
    const std::uint64_t floor = std::uint64_t(64) << 20;
    if (file_size > 0 && ratio > (std::uint64_t(1) << 63) / file_size) return UINT64_MAX;
    return std::max(floor, ratio * file_size);
  }

  ZSTD_DCtx* dctx_;
  std::vector<char> in_buf_;
  std::uint64_t max_decoded_;
  ZSTD_inBuffer in_{nullptr, 0, 0};
  std::uint64_t in_file_offset_ = 0;  // file offset of in_buf_[0]
  std::uint64_t decoded_ = 0;         // decoded bytes before the next read()
  std::uint64_t frame_start_ = 0;
  bool between_frames_ = true;
  bool eof_ = false;
  std::vector<RestartPoint> frames_;
};

}  // namespace

ByteSource::ByteSource(std::string path, std::FILE* file, std::uint64_t size)
    : path_(std::move(path)), file_(file), file_size_(size) {}

ByteSource::~ByteSource() {
  std::fclose(file_);
}

std::unique_ptr<ByteSource> ByteSource::open(const std::string& path) {
  std::FILE* f = openInputFile(path, "the trace").release();  // a regular file only
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  std::fseek(f, 0, SEEK_SET);
  unsigned char magic[4] = {0, 0, 0, 0};
  const std::size_t n = std::fread(magic, 1, 4, f);
  std::fseek(f, 0, SEEK_SET);
  const auto bytes = static_cast<std::uint64_t>(size < 0 ? 0 : size);
  if (n == 4 && std::memcmp(magic, kZstdMagic, 4) == 0) {
    return std::make_unique<ZstdSource>(path, f, bytes);
  }
  return std::make_unique<PlainSource>(path, f, bytes);
}

}  // namespace fdit::trace
