#include "fuzz_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fdit::fuzz {

namespace fs = std::filesystem;

namespace {

// "fdit-fuzz-0000012345": the pid at a fixed width, so that the scratch paths, and every code
// path that walks them, are the same from one run to the next (a fixed seed then repeats its
// run exactly: scripts/fuzz-regress.sh).
std::string scratchName() {
  char name[32];
  std::snprintf(name, sizeof name, "fdit-fuzz-%010d", static_cast<int>(::getpid()));
  return name;
}

}  // namespace

const std::string& scratchFolder() {
  static const std::string dir = [] {
    const fs::path d = fs::temp_directory_path() / scratchName();
    fs::create_directories(d / "inputs");
    // A copy, not a link to the checkout's scenes/: a link resolves to the clone's own path,
    // whose length moves the coverage of the harnesses that open scenes (recipe, campaign),
    // so the same commit cloned elsewhere would fuzz a different run.
    std::error_code ec;
    fs::copy(fs::path(FDIT_SOURCE_DIR) / "scenes", d / "scenes",
             fs::copy_options::recursive | fs::copy_options::skip_existing, ec);
    // Removed at exit; a crashed run leaves it for the reproduction.
    std::atexit([] {
      std::error_code e;
      fs::remove_all(fs::temp_directory_path() / scratchName(), e);
    });
    return d.string();
  }();
  return dir;
}

std::string writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (fs::path(scratchFolder()) / "inputs" / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) reportEscaped(("cannot write the fuzz input " + path).c_str());
  return path;
}

void reportEscaped(const char* what) {
  std::fprintf(stderr, "fuzz: not a user's error (the CLI would say 'internal error'): %s\n", what);
  std::abort();
}

}  // namespace fdit::fuzz
