// A trace never replaces the file at its name until it is complete (README, "Limits and
// safety"): it is written into a temporary of its own beside that name and renamed at close().

#include <sys/stat.h>

#include <filesystem>
#include <stdexcept>

#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

namespace fs = std::filesystem;

std::size_t partialsIn(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    n += e.path().extension() == ".partial" ? 1 : 0;
  }
  return n;
}

ino_t inode(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 ? st.st_ino : 0;
}

TEST_F(TraceTest, AnOldTraceStaysUntilTheNewOneIsComplete) {
  for (const auto& ext : allExtensions()) {
    const std::string path = file("run" + ext);
    spit(path, "the user's old trace");
    const ino_t before = inode(path);
    {
      TraceWriter w(path, syntheticHeader(smallSpec()));
      Recorder rec;
      emitSyntheticRun(smallSpec(), rec);
      for (const Record& r : rec.records) w.write(r.event);
      EXPECT_EQ(slurp(path), "the user's old trace") << ext;  // written elsewhere so far
      EXPECT_TRUE(fs::exists(w.partialPath())) << ext;
      EXPECT_EQ(fs::path(w.partialPath()).parent_path(), fs::path(path).parent_path());
      w.close();
    }
    EXPECT_NE(inode(path), before) << ext;  // a new file renamed over it, not rewritten in place
    EXPECT_GT(readAll(path).size(), 5u) << ext;
    EXPECT_EQ(partialsIn(dir_), 0u) << ext;
  }
}

TEST_F(TraceTest, AWriterThatIsDiscardedLeavesTheOldFileAndNoTemporary) {
  const std::string path = file("run.jsonl");
  spit(path, "old");
  {
    TraceWriter w(path, syntheticHeader(smallSpec()));
    w.discard();
  }
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(partialsIn(dir_), 0u);
}

// An exception unwinding through a writer (a failed run) leaves the old file and, beside it,
// the readable partial trace.
TEST_F(TraceTest, AnExceptionKeepsThePartialTraceBesideTheOldFile) {
  const std::string path = file("run.fdtrace");
  spit(path, "old");
  std::string partial;
  try {
    TraceWriter w(path, syntheticHeader(smallSpec()));
    partial = w.partialPath();
    Recorder rec;
    emitSyntheticRun(smallSpec(), rec);
    w.write(rec.records[0].event);
    throw std::runtime_error("the run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(slurp(path), "old");
  bool truncated = false;
  EXPECT_EQ(readAll(partial, &truncated).size(), 1u);
  EXPECT_TRUE(truncated);
}

TEST_F(TraceTest, TwoWritersOfOneNameNeverShareAFile) {
  const std::string path = file("run.jsonl");
  TraceWriter a(path, syntheticHeader(smallSpec()));
  TraceWriter b(path, syntheticHeader(smallSpec()));
  EXPECT_NE(a.partialPath(), b.partialPath());
  a.close();
  b.close();
  EXPECT_EQ(readAll(path).size(), 0u);  // the header only: a whole trace, whichever came last
  EXPECT_EQ(partialsIn(dir_), 0u);
}

TEST_F(TraceTest, ATraceInAFolderThatDoesNotExistIsAUsageErrorNamingIt) {
  const std::string path = file("no/such/folder/run.jsonl");
  try {
    TraceWriter w(path, syntheticHeader(smallSpec()));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fdit::trace
