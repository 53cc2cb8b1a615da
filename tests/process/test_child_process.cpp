// Child processes without a shell: how each ended (exit code, signal by name, time-out), what
// it wrote, and a pool that keeps at most J running, returns every job, skips those whose
// prerequisite failed, and leaves nothing running when it is abandoned.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "fdit/process/child_process.h"
#include "fdit/process/self_executable.h"

namespace fdit::process {
namespace {

Command program(std::vector<std::string> argv, std::string output_file = "") {
  return {std::move(argv), std::move(output_file), 0, 2};
}

Command shell(const std::string& script, double timeout = 0, double grace = 2) {
  return {{"sh", "-c", script}, "", timeout, grace};
}

Job job(Command command, std::vector<std::size_t> after = {}) {
  return {std::move(command), std::move(after)};
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(ChildProcess, ReportsTheExitCode) {
  const Result zero = run(shell("exit 0"));
  EXPECT_TRUE(zero.ran);
  EXPECT_TRUE(zero.ok());
  EXPECT_EQ(zero.exit_code, 0);
  const Result three = run(shell("exit 3"));
  EXPECT_FALSE(three.ok());
  EXPECT_EQ(three.exit_code, 3);
  EXPECT_EQ(three.signal, 0);
  EXPECT_FALSE(three.timed_out);
  EXPECT_EQ(three.describe(), "exit code 3");
}

TEST(ChildProcess, AChildKilledByASignalReportsItsName) {
  const Result r = run(shell("kill -SEGV $$"));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.signal, SIGSEGV);
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_EQ(r.describe(), "killed by SIGSEGV");
  EXPECT_EQ(signalName(SIGKILL), "SIGKILL");
}

TEST(ChildProcess, CapturesStdoutAndStderrWithStdinEmpty) {
  const Result r = run(shell("echo out; echo err >&2; cat; printf 'no newline'"));
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.output, "out\nerr\nno newline");
  // More than a pipe holds at once.
  const Result big = run(shell("head -c 1000000 /dev/zero"));
  EXPECT_EQ(big.output.size(), 1000000u);
}

TEST(ChildProcess, WritesOutputToAFileInstead) {
  // One name a process: other checkouts may run this suite at the same moment.
  const std::string file =
      (std::filesystem::temp_directory_path() / ("fdit-process-log-" + std::to_string(getpid())))
          .string();
  const Result r = run(program({"sh", "-c", "echo out; echo err >&2"}, file));
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.output, "");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "out\nerr\n");
  std::filesystem::remove(file);
}

TEST(ChildProcess, ArgumentsReachTheProgramAsTheyAreWithNoShell) {
  const Result r = run(program({"printf", "[%s]", "two words", "$HOME", "", "*"}));
  EXPECT_EQ(r.output, "[two words][$HOME][][*]");
}

TEST(ChildProcess, AProgramThatCannotStartThrows) {
  EXPECT_THROW(run(program({"/no/such/program"})), std::runtime_error);
  EXPECT_THROW(run(program({"sh", "-c", "true"}, "/no/such/folder/log")), std::runtime_error);
  EXPECT_THROW(run(program({})), std::runtime_error);
}

TEST(ChildProcess, ASleepingChildIsEndedAtItsTimeOut) {
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run(shell("echo started; exec sleep 30", 0.3, 2));
  const double took = secondsSince(t0);
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.signal, SIGTERM);
  EXPECT_EQ(r.output, "started\n");
  EXPECT_GE(r.seconds, 0.3);
  EXPECT_LT(took, 0.3 + 2);
  EXPECT_NE(r.describe().find("timed out after"), std::string::npos) << r.describe();
  EXPECT_NE(r.describe().find("(killed by SIGTERM)"), std::string::npos) << r.describe();
}

TEST(ChildProcess, AChildThatIgnoresSigtermIsKilledAfterTheGrace) {
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run(shell("trap '' TERM; exec sleep 30", 0.2, 0.5));
  EXPECT_TRUE(r.timed_out);
  EXPECT_EQ(r.signal, SIGKILL);
  EXPECT_GE(r.seconds, 0.2 + 0.5);
  EXPECT_LT(secondsSince(t0), 5);
}

TEST(ChildProcess, AChildThatEndsInTimeIsNotTimedOut) {
  const Result r = run(shell("exit 0", 10));
  EXPECT_TRUE(r.ok());
  EXPECT_FALSE(r.timed_out);
  EXPECT_LT(r.seconds, 10);
}

// Issue 22, finding 6: a time-out of 1e12 s overflowed the deadline into the past, so every
// child was ended at once and recorded as timed out. A time-out past the clock's range is none.
TEST(ChildProcess, ATimeOutPastTheClocksRangeNeverEndsTheChild) {
  for (const double timeout : {1e12, 1e300, std::numeric_limits<double>::infinity()}) {
    const auto t0 = std::chrono::steady_clock::now();
    const Result r = run(shell("sleep 0.3; exit 2", timeout));
    EXPECT_FALSE(r.timed_out) << timeout;
    EXPECT_EQ(r.exit_code, 2) << timeout;
    EXPECT_GE(secondsSince(t0), 0.3) << timeout;
  }
}

TEST(ChildProcess, SelfExecutableIsThisTestProgram) {
  const std::string self = selfExecutable();
  EXPECT_TRUE(std::filesystem::is_regular_file(self)) << self;
  EXPECT_EQ(std::filesystem::path(self).filename(), "fdit_test_process");
}

// Each job prints the clock as it starts and as it ends; no moment may see more than J.
TEST(JobPool, NeverRunsMoreThanJAtOnceAndReturnsEveryJob) {
  constexpr unsigned kParallel = 2;
  std::vector<Job> jobs;
  for (int i = 0; i < 7; ++i) {
    jobs.push_back(job(shell("date +%s%N; sleep 0.2; echo " + std::to_string(i) + "; date +%s%N")));
  }
  std::vector<std::size_t> reported;
  const auto results = runJobs(jobs, kParallel, [&](std::size_t i, const Result& r) {
    EXPECT_TRUE(r.ok()) << i << ": " << r.describe();
    reported.push_back(i);
  });
  ASSERT_EQ(results.size(), jobs.size());
  std::sort(reported.begin(), reported.end());
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(reported[i], i);

  std::vector<std::pair<long long, int>> edges;  // (time, +1 start / -1 end)
  for (std::size_t i = 0; i < results.size(); ++i) {
    std::istringstream out(results[i].output);
    long long start = 0, end = 0;
    int index = -1;
    out >> start >> index >> end;
    EXPECT_EQ(index, static_cast<int>(i)) << results[i].output;
    edges.push_back({start, +1});
    edges.push_back({end, -1});
  }
  std::sort(edges.begin(), edges.end());
  int now = 0, most = 0;
  for (const auto& [t, step] : edges) most = std::max(most, now += step);
  EXPECT_EQ(most, static_cast<int>(kParallel));
}

TEST(JobPool, AJobWhosePrerequisiteFailedIsSkipped) {
  const std::vector<Job> jobs = {job(shell("exit 1")), job(shell("exit 0"), {0}),
                                 job(shell("exit 0")), job(shell("exit 0"), {1})};
  const auto results = runJobs(jobs, 2, [](std::size_t, const Result&) {});
  EXPECT_TRUE(results[0].ran);
  EXPECT_FALSE(results[1].ran);
  EXPECT_EQ(results[1].describe(), "not run");
  EXPECT_TRUE(results[2].ok());
  EXPECT_FALSE(results[3].ran);
}

TEST(JobPool, AbandoningThePoolEndsTheJobsStillRunning) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Job> jobs = {job(shell("exec sleep 30")), job(shell("exit 4")),
                                 job(shell("exec sleep 30"))};
  EXPECT_THROW(runJobs(jobs, 2,
                       [](std::size_t, const Result& r) {
                         if (!r.ok()) throw std::runtime_error("stop: " + r.describe());
                       }),
               std::runtime_error);
  EXPECT_LT(secondsSince(t0), 5);
}

// A progress display's clock: ticks keep coming while a job runs and no job ends.
TEST(JobPool, TicksComeWhileAJobRunsAndAThrowingTickEndsThePool) {
  int ticks = 0;
  const auto results = runJobs({job(shell("sleep 0.6"))}, 1, [](std::size_t, const Result&) {},
                               {0.1, [&] { ++ticks; }});
  EXPECT_TRUE(results[0].ok()) << results[0].describe();
  EXPECT_GE(ticks, 3);  // about 6; fewer only on a very busy machine
  EXPECT_LE(ticks, results[0].seconds / 0.1 + 1);

  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(runJobs({job(shell("exec sleep 30"))}, 1, [](std::size_t, const Result&) {},
                       {0.1, [] { throw std::runtime_error("stop"); }}),
               std::runtime_error);
  EXPECT_LT(secondsSince(t0), 5);  // the job was ended, not waited for
}

}  // namespace
}  // namespace fdit::process
