// Issue 22, findings 1 and 2, run as a user runs them: one output policy for every command and
// every file it writes (no output replaces an input, through links too; an output is a regular
// file or a name not yet taken), and inputs read as regular files only, so a FIFO never blocks.

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "support/run_command.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

namespace fs = std::filesystem;

CommandResult fdit(const std::string& args) {
  // `timeout`: a command that waits on a FIFO fails the test instead of hanging it.
  return runCommand("timeout 60 " + fditCommand(args));
}
std::string scene(const std::string& name) {
  return std::string(FDIT_SOURCE_DIR) + "/scenes/" + name;
}

class Outputs : public TraceTest {
 protected:
  void SetUp() override {
    TraceTest::SetUp();
    const auto r = fdit("plan --scene " + scene("corridor-2d.yaml") +
                        " --planner eit --batches 1 --trace " + file("t.jsonl"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_EQ(::mkfifo(file("fifo").c_str(), 0600), 0);
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) {
      out.push_back(fs::relative(e.path(), dir_).string());
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  // One line naming `expected`, exit code 2, and the folder as it was (no file made, none
  // changed, the FIFO still a FIFO).
  void expectRefused(const std::string& args, const std::string& expected) {
    const auto before = entries();
    std::vector<std::string> contents;
    for (const auto& e : before) {
      contents.push_back(fs::is_regular_file(file(e)) ? slurp(file(e)) : std::string());
    }
    const auto r = fdit(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_EQ(entries(), before) << args;
    for (std::size_t i = 0; i < before.size() && i < entries().size(); ++i) {
      if (fs::is_regular_file(file(before[i]))) {
        EXPECT_EQ(slurp(file(before[i])), contents[i]) << before[i];
      }
    }
    struct stat st;
    EXPECT_TRUE(::stat(file("fifo").c_str(), &st) == 0 && S_ISFIFO(st.st_mode)) << args;
    ASSERT_TRUE(::stat("/dev/null", &st) == 0 && S_ISCHR(st.st_mode)) << args;
  }
  static std::string special(const std::string& option, const std::string& path,
                             const std::string& kind) {
    return option + " " + path + ": it is " + kind + ", not a regular file";
  }
};

TEST_F(Outputs, NoCommandWritesOverADeviceOrAFifo) {
  const std::string plan = "plan --scene " + scene("corridor-2d.yaml") + " --planner eit ";
  expectRefused(plan + "--path /dev/null", special("--path", "/dev/null", "a character device"));
  expectRefused(plan + "--trace " + file("fifo"), special("--trace", file("fifo"), "a FIFO"));
  fs::create_symlink("/dev/null", file("null.png"));
  expectRefused("render " + file("t.jsonl") + " --out " + file("null.png"),
                special("--out", file("null.png"), "a character device"));
  fs::create_symlink(file("fifo"), file("fifo.png"));  // a link to a FIFO is a FIFO
  expectRefused("render " + file("t.jsonl") + " --out " + file("fifo.png"),
                special("--out", file("fifo.png"), "a FIFO"));
  expectRefused("inspect " + file("t.jsonl") + " --screenshot " + file("fifo.png"),
                special("--screenshot", file("fifo.png"), "a FIFO"));
  expectRefused("render3d --scene " + scene("darko-shelf.yaml") + " --out " + file("fifo.png"),
                special("--out", file("fifo.png"), "a FIFO"));
  fs::create_symlink("/dev/null", file("null.jsonl"));
  expectRefused("trace convert " + file("t.jsonl") + " " + file("null.jsonl"),
                special("the output", file("null.jsonl"), "a character device"));
  fs::create_directory(file("csv"));
  fs::create_symlink(file("fifo"), file("csv/samples.csv"));
  expectRefused("trace export " + file("t.jsonl") + " --csv " + file("csv"),
                special("--csv", file("csv/samples.csv"), "a FIFO"));
  const std::string bench = "bench --scene " + scene("corridor-2d.yaml") +
                            " --planner eit --runs 1 --batches 1 --progress lines ";
  expectRefused(bench + "--table /dev/null", special("--table", "/dev/null", "a character device"));
  expectRefused(bench + "--out " + file("fifo"), special("--out", file("fifo"), "a FIFO"));
  expectRefused(bench + "--report " + file("fifo"), special("--report", file("fifo"), "a FIFO"));
}

TEST_F(Outputs, BenchNeverWritesOverItsCampaignItsRunsOrAScene) {
  fs::copy_file(scene("corridor-2d.yaml"), file("corridor.yaml"));
  spit(file("c.yaml"),
       "name: c\nruns: 1\nbatches: 1\nproblems: [corridor.yaml]\nplanners: [eit]\n");
  const std::string c = "bench " + file("c.yaml") + " --progress lines ";
  expectRefused(c + "--out " + file("r.jsonl") + " --table " + file("c.yaml"),
                "--table " + file("c.yaml") + " would replace the campaign file");
  expectRefused(c + "--out " + file("r.jsonl") + " --report " + file("c.yaml"),
                "--report " + file("c.yaml") + " would replace the campaign file");
  expectRefused(c + "--out " + file("r.jsonl") + " --table " + file("corridor.yaml"),
                "would replace a scene file of the campaign");
  expectRefused(c + "--out " + file("r.jsonl") + " --table " + file("r.jsonl"),
                "--table " + file("r.jsonl") + " is also the --out file");
  expectRefused(c + "--out " + file("c.yaml"), "--out " + file("c.yaml") + " would replace");
  // The OMPL log beside the runs file is an output too: r.c.log beside r.jsonl is taken by
  // the campaign file itself here.
  fs::copy_file(file("c.yaml"), file("r.corridor-2d.log"));
  expectRefused("bench " + file("r.corridor-2d.log") + " --progress lines --out " + file("r.jsonl"),
                "the OMPL log beside --out " + file("r.corridor-2d.log") + " would replace");
  fs::remove(file("r.corridor-2d.log"));

  const auto made = fdit(c + "--out " + file("r.jsonl"));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  expectRefused(c + "--out " + file("r.jsonl") + " --resume --table " + file("r.jsonl"),
                "--table " + file("r.jsonl") + " is also the --out file");
  expectRefused("bench --from " + file("r.jsonl") + " --table " + file("r.jsonl"),
                "--table " + file("r.jsonl") + " would replace a --from runs file");
  expectRefused("bench --from " + file("r.jsonl") + " --report " + file("r.jsonl"),
                "--report " + file("r.jsonl") + " would replace a --from runs file");
  fs::create_symlink(file("r.jsonl"), file("link.md"));
  expectRefused("bench --from " + file("r.jsonl") + " --table " + file("link.md"),
                "--table " + file("link.md") + " would replace a --from runs file");
  expectRefused("bench merge " + file("r.jsonl") + " --out " + file("m.jsonl") + " --table " +
                    file("r.jsonl"),
                "--table " + file("r.jsonl") + " would replace a runs file being merged");
  expectRefused("bench merge " + file("r.jsonl") + " --out " + file("r.jsonl"),
                "--out " + file("r.jsonl") + " would replace a runs file being merged");
  // What is allowed still works: the table beside the runs.
  const auto table = fdit("bench --from " + file("r.jsonl") + " --table " + file("t.md"));
  EXPECT_EQ(table.exit_code, 0) << table.output;
  EXPECT_TRUE(fs::is_regular_file(file("t.md")));
}

TEST_F(Outputs, TraceExportNeverReplacesItsTrace) {
  fs::create_directory(file("d"));
  fs::rename(file("t.jsonl"), file("d/samples.csv"));
  expectRefused("trace export " + file("d/samples.csv") + " --csv " + file("d"),
                "--csv " + file("d/samples.csv") + " would replace the input trace");
  EXPECT_EQ(fdit("trace validate " + file("d/samples.csv")).exit_code, 0);
}

TEST_F(Outputs, TheGalleryNeverReplacesARecipe) {
  fs::create_directory(file("out"));
  spit(file("out/index.json"), "figure: g\nrun: {scene: " + scene("corridor-2d.yaml") +
                                   ", planner: eit, batches: 1}\npanels:\n  - name: a\n");
  expectRefused("gallery " + file("out/index.json") + " --out " + file("out"),
                "the index " + file("out/index.json") + " would replace the recipe");
}

TEST_F(Outputs, AnInputThatIsAFifoIsRefusedAtOnce) {
  const std::string fifo = file("fifo");
  const std::string refused = fifo + ": cannot read ";
  expectRefused("trace info " + fifo, refused + "the trace: it is a FIFO, not a regular file");
  expectRefused("trace validate " + fifo, refused + "the trace: it is a FIFO");
  expectRefused("render " + fifo + " --out " + file("x.png"), refused + "the trace: it is a FIFO");
  expectRefused("scene check " + fifo, refused + "the scene file: it is a FIFO");
  expectRefused("bench --from " + fifo, refused + "the runs file: it is a FIFO");
  // A robot scene whose URDF is a FIFO: refused at the scene's urdf key.
  spit(file("robot.yaml"), "dimension: 1\nstart: [0]\ngoal: {state: [0.5]}\nrobot: {urdf: fifo}\n");
  expectRefused("scene check " + file("robot.yaml"),
                "robot.yaml:4:15: cannot read the URDF file '" + fifo + "': it is a FIFO");
  spit(file("path.txt"), "0 0 0 0 0 0 0 0\n");
  expectRefused("render3d --scene " + scene("darko-shelf.yaml") + " --config path --path " + fifo +
                    " --out " + file("x.png"),
                refused + "the path file: it is a FIFO");
}

}  // namespace
}  // namespace fdit::trace
