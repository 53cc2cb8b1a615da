// The temporary files an index is written through: a write removes the ones its dead (or long
// gone) writers left, never a live writer's; and a writer killed in the middle of its write
// leaves its temporary file, never half an index under TRACE.fdidx.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "fdit/trace/index_file.h"
#include "fdit/trace/index_temp_files.h"
#include "fdit/trace/trace_index.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

namespace fs = std::filesystem;

void age(const std::string& path, int seconds) {
  fs::last_write_time(path, fs::file_time_type::clock::now() - std::chrono::seconds(seconds));
}

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// A PID no process has: a child that has exited and been reaped. (Its number could be handed
// out again at once only after the kernel's PID counter wraps around.)
long deadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(IndexTempPid, IsReadFromTheNameOfThisIndexsTemporaryFilesOnly) {
  EXPECT_EQ(indexTempPid("t.fdtrace.fdidx.tmp-4242", "t.fdtrace.fdidx"), 4242);
  EXPECT_EQ(indexTempPid("t.fdtrace.fdidx.tmp-1", "t.fdtrace.fdidx"), 1);
  EXPECT_EQ(indexTempPid("t.fdtrace.fdidx.tmp-2147483647", "t.fdtrace.fdidx"), 2147483647);
  for (const char* other :
       {"t.fdtrace.fdidx", "t.fdtrace.fdidx.tmp-", "t.fdtrace.fdidx.tmp-0",
        "t.fdtrace.fdidx.tmp-012", "t.fdtrace.fdidx.tmp--1", "t.fdtrace.fdidx.tmp-+1",
        "t.fdtrace.fdidx.tmp-12x", "t.fdtrace.fdidx.tmp-2147483648",
        "t.fdtrace.fdidx.tmp-99999999999", "u.fdtrace.fdidx.tmp-12", "t.fdtrace.fdidx.tmp-12.old",
        "t.fdtrace.fdidx.tmp-12 ", "xt.fdtrace.fdidx.tmp-12"}) {
    EXPECT_FALSE(indexTempPid(other, "t.fdtrace.fdidx")) << other;
  }
  EXPECT_EQ(indexTempPathFor("a/t.fdidx"), "a/t.fdidx.tmp-" + std::to_string(::getpid()));
}

class IndexTempFiles : public TraceTest {
 protected:
  std::string writeAged() {
    SyntheticRunSpec s = smallSpec();
    s.batches = 3;
    writeSynthetic("t.fdtrace", s);
    const std::string path = file("t.fdtrace");
    age(path, 60);
    return path;
  }
  std::string temp(long pid) const {
    return indexPathFor(file("t.fdtrace")) + ".tmp-" + std::to_string(pid);
  }
};

TEST_F(IndexTempFiles, AWriteRemovesTheStaleOnesAndLeavesLiveWritersAlone) {
  const std::string path = writeAged();
  const long dead = deadPid();
  const long parent = ::getppid();  // alive: it runs this test
  ASSERT_NE(parent, 1);
  write(fs::path(temp(dead)).filename().string(), "half an index of a killed writer");
  write(fs::path(temp(parent)).filename().string(), "a live writer's");
  const std::string old_live = temp(1);  // PID 1 is alive, but its file is hours old
  write(fs::path(old_live).filename().string(), "left by a writer whose PID was reused");
  age(old_live, 2 * kStaleTempSeconds);
  // Not temporary files of this index, whatever their age or PID.
  write("t.fdtrace.fdidx.tmp-0", "");
  write("t.fdtrace.fdidx.tmp-" + std::to_string(dead) + ".keep", "");
  write("other.fdtrace.fdidx.tmp-" + std::to_string(dead), "");
  fs::create_directory(temp(dead) + "0");  // a folder with a temporary file's name
  age(file("t.fdtrace.fdidx.tmp-0"), 2 * kStaleTempSeconds);

  IndexedTrace t(path);
  EXPECT_FALSE(t.indexFromFile());
  EXPECT_TRUE(fs::exists(indexPathFor(path)));  // written
  EXPECT_FALSE(fs::exists(temp(dead)));
  EXPECT_FALSE(fs::exists(old_live));
  EXPECT_EQ(slurp(temp(parent)), "a live writer's");
  EXPECT_TRUE(fs::exists(file("t.fdtrace.fdidx.tmp-0")));
  EXPECT_TRUE(fs::exists(temp(dead) + ".keep"));
  EXPECT_TRUE(fs::exists(file("other.fdtrace.fdidx.tmp-" + std::to_string(dead))));
  EXPECT_TRUE(fs::is_directory(temp(dead) + "0"));
  EXPECT_FALSE(fs::exists(temp(::getpid())));  // its own was renamed
  EXPECT_EQ(entries(), 7u);
}

TEST_F(IndexTempFiles, ThisProcesssOwnIsAWriterOfItsAndKept) {
  // Another thread of this process writing the same index holds the name: this write gives
  // way (the index stays in memory) and its file is left alone.
  const std::string path = writeAged();
  const std::string own = temp(::getpid());
  write(fs::path(own).filename().string(), "another thread's");
  IndexedTrace t(path);
  EXPECT_FALSE(t.indexFromFile());
  EXPECT_EQ(t.index().batches(), 3u);
  EXPECT_EQ(slurp(own), "another thread's");
  EXPECT_FALSE(fs::exists(indexPathFor(path)));
  // Once it is as old as a dead writer's, the next write removes it and writes the index.
  age(own, kStaleTempSeconds + 1);
  IndexedTrace again(path);
  EXPECT_TRUE(fs::exists(indexPathFor(path)));
  EXPECT_FALSE(fs::exists(own));
}

TEST_F(IndexTempFiles, RemovalCountsOnlyTheStaleOnes) {
  const std::string index = file("x.fdidx");
  write("x.fdidx.tmp-" + std::to_string(deadPid()), "");
  write("x.fdidx.tmp-" + std::to_string(deadPid()), "");
  write("x.fdidx.tmp-" + std::to_string(::getpid()), "");
  EXPECT_EQ(removeStaleIndexTemps(index, nowNs()), 2);
  EXPECT_EQ(removeStaleIndexTemps(index, nowNs()), 0);
  EXPECT_EQ(removeStaleIndexTemps(index, nowNs() + kStaleTempSeconds * 1000000000), 1);
  EXPECT_EQ(entries(), 0u);
  EXPECT_EQ(removeStaleIndexTemps(file("no-such-folder/x.fdidx"), nowNs()), 0);
}

// The child of a fork, killed by SIGKILL when half of its index is written.
void killedMidWrite(const std::string& path) {
  const pid_t child = ::fork();
  if (child == 0) {
    setIndexWriteHookForTesting([] { ::raise(SIGKILL); });
    { IndexedTrace t(path); }
    ::_exit(3);  // the hook was not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
}

TEST_F(IndexTempFiles, AWriterKilledMidWriteLeavesNoHalfIndex) {
  const std::string path = writeAged();
  std::string good;
  {
    IndexedTrace t(path, IndexCache::kMemory);
    good = encodeIndex(t.index(), *fingerprintOf(path));
  }
  const std::string index = indexPathFor(path);
  // Over nothing: no TRACE.fdidx, only the child's temporary file with half the bytes.
  killedMidWrite(path);
  EXPECT_FALSE(fs::exists(index));
  ASSERT_EQ(entries(), 2u);
  std::string left;
  for (const auto& e : fs::directory_iterator(dir_)) {
    if (e.path().filename() != "t.fdtrace") left = e.path().string();
  }
  ASSERT_TRUE(indexTempPid(fs::path(left).filename().string(), "t.fdtrace.fdidx")) << left;
  EXPECT_EQ(slurp(left), good.substr(0, good.size() / 2));
  // Over a damaged index: that stays as it was.
  spit(index, "damaged");
  killedMidWrite(path);
  EXPECT_EQ(slurp(index), "damaged");
  // The trace, the index and the second child's file: its write removed the first one's.
  EXPECT_EQ(entries(), 3u);
  // The next open rebuilds the index, writes it whole and removes what the dead left.
  IndexedTrace t(path);
  EXPECT_FALSE(t.indexFromFile());
  EXPECT_EQ(slurp(index), good);
  EXPECT_EQ(entries(), 2u);
  IndexedTrace again(path);
  EXPECT_TRUE(again.indexFromFile());
}

}  // namespace
}  // namespace fdit::trace
