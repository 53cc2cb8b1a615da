// Issue 12's reproductions, run as a user runs them: no failure loses a file, no output
// replaces an input, and bad input is one line and exit code 2.

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "support/run_command.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

namespace fs = std::filesystem;

CommandResult fdit(const std::string& args) {
  return runCommand(fditCommand(args));
}
std::string scene(const std::string& name) {
  return std::string(FDIT_SOURCE_DIR) + "/scenes/" + name;
}
const std::string kCorridor = scene("corridor-2d.yaml");

ino_t inode(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 ? st.st_ino : 0;
}

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

class Hardening : public TraceTest {
 protected:
  // A real one-batch trace of the corridor.
  std::string plannedTrace(const std::string& name) {
    const std::string path = file(name);
    const auto r =
        fdit("plan --scene " + kCorridor + " --planner fdit --batches 1 --trace " + path);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return path;
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
  }
  // Runs a command that must fail with one line naming `expected`, exit 2, and leave the
  // folder exactly as it was.
  void expectRefused(const std::string& args, const std::string& expected) {
    const auto before = entries();
    std::vector<std::string> contents;
    for (const auto& e : before) contents.push_back(slurp(file(e)));
    const auto r = fdit(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_EQ(entries(), before) << args;
    for (std::size_t i = 0; i < before.size() && i < entries().size(); ++i) {
      EXPECT_EQ(slurp(file(before[i])), contents[i]) << before[i];
    }
  }
};

// Issue 12, finding 1: a refused run leaves a trace already at --trace as it was.
TEST_F(Hardening, ARefusedRunKeepsTheTraceAlreadyThere) {
  const std::string keep = plannedTrace("keep.jsonl");
  expectRefused("plan --scene " + kCorridor +
                    " --planner fdit --batches 2 --set max_steps=-1 --trace " + keep,
                "max_steps: expected a whole number from 0 to 100, got '-1'");
  EXPECT_GT(readAll(keep).size(), 3u);
}

// Finding 2: a failure never removes a file it did not create.
TEST_F(Hardening, AFailedConvertOrPlanKeepsTheFileAtItsOutput) {
  const std::string old_trace = plannedTrace("old.fdtrace");
  spit(file("damaged.jsonl"), "{\"type\": \"header\"\n");
  expectRefused("trace convert " + file("damaged.jsonl") + " " + old_trace, "damaged.jsonl");

  spit(file("old.jsonl"), "the user's file");
  spit(file("bad.yaml"), "dimension: 2\nbounds: [0, 1]\nstart: [0.1, 0.1]\n");
  expectRefused("plan --scene " + file("bad.yaml") + " --planner fdit --trace " + file("old.jsonl"),
                "bad.yaml:1:1: missing 'goal'");
}

// Finding 2: a trace replaces the old file by a rename when complete, never in place.
TEST_F(Hardening, PlanAndConvertReplaceAnOldTraceWholeByRenaming) {
  const std::string t = plannedTrace("t.jsonl");
  const ino_t first = inode(t);
  plannedTrace("t.jsonl");
  EXPECT_NE(inode(t), first);
  const std::string out = plannedTrace("out.fdtrace");
  const ino_t before = inode(out);
  const auto r = fdit("trace convert " + t + " " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(inode(out), before);
  EXPECT_EQ(entries(), (std::vector<std::string>{"out.fdtrace", "t.jsonl"}));
}

// Finding 3: outputs never overwrite inputs, through links too; two outputs never share a name.
TEST_F(Hardening, AnOutputThatIsAnInputIsRefused) {
  const std::string t = plannedTrace("t.jsonl");
  fs::copy_file(kCorridor, file("scene.yaml"));
  fs::create_symlink(file("scene.yaml"), file("link.yaml"));
  fs::copy_file(t, file("t.png"));
  const std::string plan = "plan --scene " + file("scene.yaml") + " --planner fdit --batches 1 ";
  expectRefused(plan + "--trace " + file("x.jsonl") + " --path " + file("x.jsonl"),
                "--path " + file("x.jsonl") + " is also the --trace file");
  expectRefused(plan + "--path " + file("scene.yaml"), "would replace the --scene file");
  expectRefused(plan + "--path " + file("link.yaml"), "would replace the --scene file");
  expectRefused("render " + file("t.png") + " --out " + file("t.png"),
                "--out " + file("t.png") + " would replace the input trace");
  expectRefused("inspect " + file("t.png") + " --screenshot " + file("t.png"),
                "--screenshot " + file("t.png") + " would replace the input trace");
  expectRefused("trace convert " + t + " " + file("t.jsonl"), "would replace the input trace");
}

// Finding 6: an output that cannot be written is the user's to fix: one line, exit 2.
TEST_F(Hardening, AnUnwritableOutputIsOneLineAndExitCode2) {
  const std::string t = plannedTrace("t.jsonl");
  const std::string nowhere = file("no-such-folder/x");
  expectRefused("render " + t + " --out " + nowhere + ".png", "cannot write " + nowhere + ".png");
  expectRefused("inspect " + t + " --screenshot " + nowhere + ".png",
                "cannot write " + nowhere + ".png");
  expectRefused("plan --scene " + kCorridor + " --planner fdit --batches 1 --path " + nowhere,
                "cannot write " + nowhere);
  expectRefused(
      "plan --scene " + kCorridor + " --planner fdit --batches 1 --trace " + nowhere + ".jsonl",
      "cannot write " + nowhere + ".jsonl");
  fs::create_directory(file("folder.png"));
  expectRefused("render " + t + " --out " + file("folder.png"),
                "cannot write " + file("folder.png") + ": it is a folder");
}

// "A killed run leaves the readable .partial beside, and says so."
TEST_F(Hardening, AnInterruptedRunLeavesItsTraceAsAPartialAndNamesIt) {
  const std::string t = file("run.jsonl");
  spit(t, "old");
  const std::string log = file("log.txt");
  const std::string cmd = fditCommand("plan --scene " + scene("dw-r16.yaml") +
                                      " --planner fdit --time 30 --trace " + t) +
                          " > " + log + " 2>&1 & echo $!";
  const auto started = runCommand(cmd);
  const pid_t pid = std::stoi(started.output);
  // Wait for the first batch to be flushed, then interrupt.
  for (int i = 0; i < 200; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    bool big = false;
    for (const auto& e : fs::directory_iterator(dir_)) {
      big = big || (e.path().extension() == ".partial" && fs::file_size(e.path()) > 100000);
    }
    if (big) break;
  }
  ::kill(pid, SIGTERM);
  for (int i = 0; i < 200 && ::kill(pid, 0) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const std::string said = slurp(log);
  EXPECT_EQ(slurp(t), "old");
  const auto at = said.find("fdit: SIGTERM (terminated); the trace so far is in ");
  ASSERT_NE(at, std::string::npos) << said;
  const std::string rest = said.substr(at + 51);
  const std::string partial = rest.substr(0, rest.find(' '));
  EXPECT_EQ(fs::path(partial).parent_path(), dir_);
  bool truncated = false;
  EXPECT_GT(readAll(partial, &truncated).size(), 0u);
  EXPECT_TRUE(truncated);
}

}  // namespace
}  // namespace fdit::trace
