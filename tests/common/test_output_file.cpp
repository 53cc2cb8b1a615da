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

}  // namespace
}  // namespace fdit
