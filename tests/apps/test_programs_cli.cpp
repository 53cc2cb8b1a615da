// `fdit COMMAND` is three programs (apps/fdit/programs.h): fdit, which draws nothing and loads
// nothing that draws, fdit-draw, which draws in 2D and loads no OSMesa or GL, and fdit-draw3d,
// which draws with OSMesa; fdit execs the one that runs a command.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace fdit {
namespace {

const char* const kCommands[] = {"plan",     "render", "gallery", "inspect",
                                 "render3d", "bench",  "scene",   "trace"};
const char* const kDrawingLibraries[] = {"libcairo",      "libOSMesa", "libGL",   "libLLVM",
                                         "libfontconfig", "libglfw",   "libglapi"};

// The loader's lines ("  PID:\tmessage") of processes that are not fdit's programs dropped: a
// sanitized build's leak check starts llvm-symbolizer (which loads libLLVM) to match its
// suppressions, and the shell runs beside; neither is what the command loads.
std::string linesOfFditPrograms(const std::string& output) {
  std::vector<std::string> lines;
  std::set<std::string> others;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    const auto colon = line.find(":\t");
    const auto program = line.find("initialize program: ");
    if (colon == std::string::npos || program == std::string::npos) continue;
    const std::string name = std::filesystem::path(line.substr(program + 20)).filename().string();
    if (name.rfind("fdit", 0) != 0) others.insert(line.substr(0, colon));
  }
  std::string kept;
  for (const std::string& line : lines) {
    const auto colon = line.find(":\t");
    if (colon != std::string::npos && others.count(line.substr(0, colon))) continue;
    kept += line + "\n";
  }
  return kept;
}

// What the dynamic loader reports fdit's programs loading (glibc's LD_DEBUG=libs), with the
// command's output.
CommandResult loaded(const std::string& args) {
  CommandResult r = runCommand("LD_DEBUG=libs " + fditCommand(args));
  r.output = linesOfFditPrograms(r.output);
  return r;
}

TEST(Programs, HelpListsEveryCommand) {
  const auto r = runCommand(fditCommand("--help"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* c : kCommands) {
    EXPECT_NE(r.output.find("\n  " + std::string(c) + " "), std::string::npos) << c;
  }
}

TEST(Programs, ACommandThatDrawsNothingLoadsNothingThatDraws) {
  for (const std::string args :
       {"--version", "plan --scene scenes/corridor-2d.yaml --planner fdit --batches 1"}) {
    const auto r = loaded(args);
    ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("libompl"), std::string::npos) << "LD_DEBUG said nothing:\n"
                                                           << r.output;
    for (const char* library : kDrawingLibraries) {
      EXPECT_EQ(r.output.find(library), std::string::npos) << args << " loads " << library;
    }
  }
}

TEST(Programs, ADrawingCommandRunsInFditDrawWithTheUsersCommandLine) {
  if (!kBuildDraws) GTEST_SKIP() << "this build has no drawing commands";
  const auto help = loaded("render --help");
  ASSERT_EQ(help.exit_code, 0) << help.output;
  EXPECT_NE(help.output.find("libcairo"), std::string::npos) << "not handed over:\n" << help.output;
  // The usage line names the program as the user called it, as one program would.
  EXPECT_NE(help.output.find("Usage: " + std::string(FDIT_BINARY) + " render [OPTIONS] trace"),
            std::string::npos)
      << help.output;
  // Its messages and exit codes are the drawing program's own.
  const auto bad = runCommand(fditCommand("render no-such.fdtrace --final --out x.png"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_EQ(bad.output.rfind("fdit: error: ", 0), 0u) << bad.output;
  EXPECT_NE(bad.output.find("no-such.fdtrace"), std::string::npos) << bad.output;
}

// What OSMesa brings (libLLVM is most of a drawing process's start-up), and GL.
const char* const k3dLibraries[] = {"libOSMesa", "libGL", "libLLVM", "libglapi", "libglfw"};

TEST(Programs, A2dDrawingLoadsNothingOf3d) {
  if (!kBuildDraws) GTEST_SKIP() << "this build has no drawing commands";
  const std::string dir = testing::TempDir() + "programs-2d";
  std::filesystem::create_directories(dir);
  const std::string trace = dir + "/t.fdtrace";
  const auto plan =
      runCommand(fditCommand("plan --scene scenes/corridor-2d.yaml --planner fdit "
                             "--batches 1 --trace '" +
                             trace + "'"));
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  for (const std::string& args : std::vector<std::string>{
           "render --help", "render '" + trace + "' --final --out '" + dir + "/f.png'",
           "render '" + trace + "' --final --out '" + dir + "/f.svg'"}) {
    const auto r = loaded(args);
    ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("libcairo"), std::string::npos) << args << ": not handed over:\n"
                                                            << r.output;
    for (const char* library : k3dLibraries) {
      EXPECT_EQ(r.output.find(library), std::string::npos) << args << " loads " << library;
    }
  }
  EXPECT_GT(std::filesystem::file_size(dir + "/f.png"), 0u);
}

TEST(Programs, A3dCommandRunsWithOsmesa) {
  if (!kBuildDraws) GTEST_SKIP() << "this build has no drawing commands";
  for (const std::string args : {"render3d --help", "inspect --help"}) {
    const auto r = loaded(args);
    ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("libOSMesa"), std::string::npos) << args << ": not handed over:\n"
                                                             << r.output;
    EXPECT_EQ(r.output.find("libGL."), std::string::npos) << args << " loads libGL";
    EXPECT_NE(
        r.output.find("Usage: " + std::string(FDIT_BINARY) + " " + args.substr(0, args.find(' '))),
        std::string::npos)
        << r.output;
  }
}

TEST(Programs, EachDrawingProgramHandsOnWhatIsNotItsOwn) {
  if (!kBuildDraws) GTEST_SKIP() << "this build has no drawing commands";
  const std::filesystem::path dir = std::filesystem::path(FDIT_BINARY).parent_path();
  // fdit-draw started for a 3D command, fdit-draw3d for a 2D one: each reaches the other.
  const auto to3d =
      runCommand("LD_DEBUG=libs '" + (dir / "fdit-draw").string() + "' render3d --help");
  ASSERT_EQ(to3d.exit_code, 0) << to3d.output;
  EXPECT_NE(to3d.output.find("libOSMesa"), std::string::npos) << to3d.output;
  const auto to2d = runCommand("'" + (dir / "fdit-draw3d").string() + "' render --help");
  ASSERT_EQ(to2d.exit_code, 0) << to2d.output;
  EXPECT_NE(to2d.output.find(" render [OPTIONS] trace"), std::string::npos) << to2d.output;
}

TEST(Programs, WithoutDrawingADrawingCommandIsOneLineAndExitCode2) {
  if (kBuildDraws) GTEST_SKIP() << "this build draws";
  const auto help = runCommand(fditCommand("--help"));
  EXPECT_NE(help.output.find("(not in this build: it was configured with -DFDIT_VIZ=OFF)"),
            std::string::npos)
      << help.output;
  for (const auto& [args, what] : std::initializer_list<std::pair<std::string, std::string>>{
           {"render t.fdtrace --final --out x.png", "render"},
           {"gallery gallery --out x", "gallery"},
           {"bench --scene scenes/corridor-2d.yaml --runs 1 --plots x", "bench --plots"}}) {
    const auto r = runCommand(fditCommand(args));
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_EQ(r.output, "fdit: error: fdit " + what +
                            " draws, and this build has no drawing commands (it was configured "
                            "with -DFDIT_VIZ=OFF)\n");
  }
}

}  // namespace
}  // namespace fdit
