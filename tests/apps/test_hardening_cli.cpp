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
  if (!kBuildDraws) GTEST_SKIP() << "it runs commands that draw, which this build has not";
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
  if (!kBuildDraws) GTEST_SKIP() << "it runs commands that draw, which this build has not";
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
                "--out " + file("folder.png") + ": it is a folder");
}

// Finding 6: folders a command creates (gallery --out, bench --out and --plots, trace export
// --csv) are the user's to fix too; a row too wide for a raster image is refused before drawing.
TEST_F(Hardening, AnOutputFolderThatCannotBeMadeAndAnOversizedRowAreOneLine) {
  if (!kBuildDraws) GTEST_SKIP() << "it runs commands that draw, which this build has not";
  const std::string t = plannedTrace("t.jsonl");
  expectRefused(
      "gallery " + std::string(FDIT_SOURCE_DIR) + "/gallery --only fig3 --out " + t + "/g",
      "cannot create the folder " + t + "/g");
  expectRefused("trace export " + t + " --csv " + t + "/csv",
                "cannot create the folder " + t + "/csv: Not a directory");
  expectRefused("bench --scene " + kCorridor + " --planner eit --runs 1 --out " + t + "/b.jsonl",
                "cannot create the folder " + t + ": ");
  expectRefused("render " + t + " --pick most-steps --row --size 5000x5000 --out " + file("r.png"),
                "px, and it is drawn at most 32767 px each way");
}

// Finding 10: a 300-digit number in a flag is quoted by its first 40 characters only.
TEST_F(Hardening, AHugeNumberInAFlagIsQuotedShort) {
  if (!kBuildDraws) GTEST_SKIP() << "it runs commands that draw, which this build has not";
  const std::string t = plannedTrace("t.jsonl");
  const std::string huge = "1" + std::string(300, '0');
  for (const std::string& args :
       {"render " + t + " --size " + huge + "x100 --out " + file("x.png"),
        "inspect " + t + " --size " + huge + "x100 --screenshot " + file("x.png"),
        "gallery " + std::string(FDIT_SOURCE_DIR) + "/gallery -j " + huge + " --out " + file("g"),
        "gallery " + std::string(FDIT_SOURCE_DIR) + "/gallery -j -1 --out " + file("g"),
        "plan --scene " + kCorridor + " --seed " + huge, "trace query " + t + " --query " + huge,
        "plan --scene " + kCorridor + " --planner fdit --set phi_max=" + huge + "e" + huge}) {
    const auto r = fdit(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_LT(r.output.size(), 250u) << r.output;
  }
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

// Finding 4: the time limit bounds one motion check, however fine the resolution the scene
// may have (the finest allowed here: 1.5e-6 on the corridor's diagonal, discrete checking).
TEST_F(Hardening, TheTimeLimitBoundsAFineDiscreteMotionCheck) {
  std::string text = slurp(kCorridor);
  text.replace(text.find("resolution: "), std::string("resolution: ").size(),
               "motion_check: discrete\nresolution: 0.0000015 #");
  spit(file("fine.yaml"), text);
  for (const char* planner : {"fdit", "rrtconnect"}) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r =
        fdit("plan --scene " + file("fine.yaml") + " --planner " + planner + " --time 0.3");
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_LT(s, 3.0) << planner;  // 0.3 s and the start-up, with room for a loaded machine
  }
}

// Finding 6: scene values the planner cannot handle are refused when the scene is read.
TEST_F(Hardening, SceneValuesThePlannerCannotHandleAreOneLine) {
  const std::string scene_text = slurp(kCorridor);
  const auto variant = [&](const std::string& from, const std::string& to) {
    std::string t = scene_text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  spit(file("d65.yaml"), variant("dimension: 2", "dimension: 65"));
  expectRefused("scene check " + file("d65.yaml"), "expected a dimension from 1 to 64");
  spit(file("wide.yaml"),
       "dimension: 2\nbounds: [-1e308, 1e308]\nstart: [0, 0]\ngoal: {state: [1, 1]}\n");
  expectRefused("plan --scene " + file("wide.yaml"), "beyond what a double holds");
  spit(file("dup.yaml"), scene_text + "time_limit: 5\n");
  expectRefused("scene check " + file("dup.yaml"), "duplicate key 'time_limit' (first at line");
  expectRefused("scene check " + dir_.string(), "cannot read the scene file: it is a folder");
  expectRefused("scene check /dev/zero",
                "/dev/zero: cannot read the scene file: it is a character device, not a regular "
                "file");
}

// Finding 9: validate, info and render agree on what is valid, and validate checks values.
TEST_F(Hardening, ValidateInfoAndRenderAgreeOnADamagedTrace) {
  if (!kBuildDraws) GTEST_SKIP() << "it runs commands that draw, which this build has not";
  const std::string good = slurp(plannedTrace("t.jsonl"));
  const auto q = good.find("\"type\":\"query\"");
  ASSERT_NE(q, std::string::npos);
  std::string bad = good;
  bad.replace(bad.find("\"steps\":", q), 8, "\"stepz\":");
  spit(file("bad.jsonl"), bad);
  std::vector<std::string> said;
  for (const std::string& cmd :
       {"trace validate " + file("bad.jsonl"), "trace info " + file("bad.jsonl"),
        "render " + file("bad.jsonl") + " --final --out " + file("x.png"),
        "inspect " + file("bad.jsonl") + " --screenshot " + file("x.png")}) {
    const auto r = fdit(cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    said.push_back(r.output);
  }
  for (const auto& s : said) EXPECT_EQ(s, said[0]);
  EXPECT_FALSE(fs::exists(file("x.png")));

  std::string nan = good;
  const auto x = nan.find("\"x\":[", nan.find('\n')) + 5;
  nan.replace(x, nan.find(',', x) - x, "\"NaN\"");
  spit(file("nan.jsonl"), nan);
  expectRefused("trace validate " + file("nan.jsonl"), "is not a finite number");
}

// Finding 5: a record beyond the limit says the limit and how to raise it; a bad value for the
// variable is named too.
TEST_F(Hardening, RecordLimitIsNamedWithItsVariable) {
  const std::string t = plannedTrace("t.jsonl");
  auto r = runCommand("FDIT_MAX_RECORD_BYTES=1000 " + fditCommand("trace validate " + t));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("(line 1): a line longer than the limit of 1000 bytes for one trace "
                          "record (FDIT_MAX_RECORD_BYTES=<bytes> raises it)"),
            std::string::npos)
      << r.output;
  r = runCommand("FDIT_MAX_RECORD_BYTES=lots " + fditCommand("trace validate " + t));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("environment: FDIT_MAX_RECORD_BYTES: expected a whole number"),
            std::string::npos)
      << r.output;
  r = runCommand("FDIT_MAX_RECORD_BYTES=100000000 " + fditCommand("trace validate " + t));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace fdit::trace
