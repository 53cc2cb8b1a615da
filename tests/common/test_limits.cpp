#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fdit/common/input_error.h"
#include "fdit/common/limits.h"

namespace fdit {
namespace {

TEST(Limits, SayTheLimitAndHowToRaiseIt) {
  EXPECT_EQ(describeLimit(Limit::kInputBytes),
            "the limit of 4 MiB for a scene, URDF, recipe or path file "
            "(FDIT_MAX_INPUT_BYTES=<bytes> raises it)");
  EXPECT_EQ(describeLimit(Limit::kRecordBytes),
            "the limit of 16 MiB for one trace record (FDIT_MAX_RECORD_BYTES=<bytes> raises it)");
  EXPECT_EQ(formatBytes(17), "17 bytes");
  EXPECT_EQ(formatBytes(1536), "1.5 KiB");
  EXPECT_EQ(formatBytes(std::uint64_t(3) << 30), "3 GiB");
}

TEST(Limits, ABoundedReadStopsAtTheLimit) {
  const auto f = std::filesystem::temp_directory_path() / "fdit-limits-big.txt";
  std::ofstream(f) << std::string((std::size_t(4) << 20) + 1, 'x');
  try {
    readBoundedFile(f.string(), "the scene file");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, f.string());
    EXPECT_NE(std::string(e.what()).find("the scene file is larger than the limit of 4 MiB"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(f);
}

TEST(Limits, AFolderOrAMissingFileIsNamed) {
  const auto dir = std::filesystem::temp_directory_path();
  try {
    readBoundedFile(dir.string(), "the recipe");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read the recipe: it is a folder"),
              std::string::npos);
  }
  EXPECT_THROW(readBoundedFile((dir / "no-such-file").string(), "x"), InputError);
  const auto f = dir / "fdit-limits-small.txt";
  std::ofstream(f) << "dimension: 2\n";
  EXPECT_EQ(readBoundedFile(f.string(), "x"), "dimension: 2\n");
  std::filesystem::remove(f);
}

}  // namespace
}  // namespace fdit
