#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"
#include "support/scratch_folder.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

class OutputFileTest : public test::ScratchFolder {
 protected:
  static std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
};

TEST_F(OutputFileTest, AppearsOnlyWhenCommittedAndReplacesTheOldFileWhole) {
  const std::string path = file("out.txt");
  std::ofstream(path) << "old";
  {
    OutputFile out(path);
    out.stream() << "new";
    EXPECT_EQ(slurp(path), "old");
    EXPECT_EQ(fs::path(out.temporaryPath()).parent_path(), dir_);
    out.commit();
  }
  EXPECT_EQ(slurp(path), "new");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(OutputFileTest, AFailureLeavesTheOldFileAndRemovesOnlyItsTemporary) {
  const std::string path = file("out.txt");
  std::ofstream(path) << "old";
  {
    OutputFile out(path);
    out.stream() << "half";
  }
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(OutputFileTest, TwoWritersOfOneNameUseTwoTemporaries) {
  OutputFile a(file("x")), b(file("x"));
  EXPECT_NE(a.temporaryPath(), b.temporaryPath());
}

TEST_F(OutputFileTest, AFolderOrAMissingFolderIsAUsageError) {
  EXPECT_THROW(OutputFile(dir_.string()), UsageError);
  EXPECT_THROW(OutputFile(file("no/such/x.txt")), UsageError);
}

TEST_F(OutputFileTest, AnOutputThatIsAnInputIsRefusedThroughLinksToo) {
  const std::string scene = file("scene.yaml");
  std::ofstream(scene) << "x";
  fs::create_symlink(scene, file("soft.yaml"));
  fs::create_hard_link(scene, file("hard.yaml"));
  const std::vector<NamedFile> in{{"the --scene file", scene}};
  for (const std::string& out :
       {scene, file("soft.yaml"), file("hard.yaml"), (dir_ / "." / "scene.yaml").string()}) {
    try {
      refuseOutputsOverInputs({{"--path", out}}, in);
      FAIL() << out;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("--path " + out + " would replace the --scene file"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(refuseOutputsOverInputs({{"--path", file("other.txt")}}, in));
  EXPECT_NO_THROW(refuseOutputsOverInputs({{"--path", ""}}, in));
}

TEST_F(OutputFileTest, TwoOutputsOfOneNameAreRefusedEvenBeforeTheyExist) {
  try {
    refuseOutputsOverInputs({{"--trace", file("a")}, {"--path", (dir_ / "." / "a").string()}}, {});
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("is also the --trace file"), std::string::npos);
  }
}

// Issue 22, finding 2: as root, renaming over /dev/null replaced the device with a file; a FIFO
// at an output's name would be replaced the same way. Anything but a regular file is refused,
// through a link too, before a temporary is made.
TEST_F(OutputFileTest, ADeviceAFifoOrASocketIsNoOutput) {
  ASSERT_EQ(::mkfifo(file("fifo").c_str(), 0600), 0);
  fs::create_symlink("/dev/null", file("null-link"));
  for (const auto& [path, kind] :
       {std::pair<std::string, std::string>{"/dev/null", "a character device"},
        {file("fifo"), "a FIFO"},
        {file("null-link"), "a character device"}}) {
    try {
      refuseOutputsOverInputs({{"--path", path}}, {});
      ADD_FAILURE() << path;
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()), "--path " + path + ": it is " + kind +
                                           ", not a regular file; an output is a regular file "
                                           "or a name not yet taken");
    }
    EXPECT_THROW(OutputFile{path}, UsageError) << path;
  }
  struct stat st;
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(entries(), 2u);  // the FIFO and the link, no temporary beside them
}

// Finding 5: a name of 240-255 characters failed only at the temporary ("File name too
// long"); it is refused first, with the limit.
TEST_F(OutputFileTest, ANameTooLongForItsTemporaryIsRefusedWithTheLimit) {
  const std::string fits = file(std::string(236, 'a') + ".png");  // 240 characters
  EXPECT_NO_THROW(refuseOutputsOverInputs({{"--out", fits}}, {}));
  const std::string longer = file(std::string(237, 'a') + ".png");
  try {
    refuseOutputsOverInputs({{"--out", longer}}, {});
    ADD_FAILURE();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("its file name has 241 characters; an output's may have "
                                         "at most 240"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(OutputFile{longer}, UsageError);
  OutputFile ok(fits);
  ok.stream() << "x";
  ok.commit();
  EXPECT_EQ(slurp(fits), "x");
}

}  // namespace
}  // namespace fdit
