#include "fdit/common/output_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace fdit {

OutputFile::OutputFile(std::string path)
    : path_(std::move(path)), partial_(path_ + ".partial"), out_(partial_, std::ios::binary) {
  if (!out_) {
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  }
}

OutputFile::~OutputFile() {
  if (!committed_) {
    out_.close();
    std::remove(partial_.c_str());
  }
}

void OutputFile::commit() {
  out_.flush();
  out_.close();
  if (!out_) throw std::runtime_error("error while writing " + path_);
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) {
    throw std::runtime_error("cannot move " + partial_ + " to " + path_ + ": " +
                             std::strerror(errno));
  }
  committed_ = true;
}

}  // namespace fdit
