#pragma once

#include <fstream>
#include <string>

namespace fdit {

// An output file that appears under its name only when complete: the bytes go to
// "<path>.partial", commit() renames that onto <path>, and an OutputFile destroyed without
// commit() (an error, an exception) removes the partial file. A failed run leaves nothing behind.
class OutputFile {
 public:
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // Flushes, closes and renames; throws std::runtime_error when any of it fails.
  void commit();

 private:
  std::string path_;
  std::string partial_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace fdit
