#include "programs.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "fdit/common/input_error.h"
#include "fdit/common/usage_error.h"
#include "fdit/process/self_executable.h"

namespace fdit::cli {
namespace {

namespace fs = std::filesystem;

// FDIT_DRAWING_PROGRAM (apps/fdit/CMakeLists.txt): fdit-draw's file name, or undefined when the
// build has none (-DFDIT_VIZ=OFF).
#ifdef FDIT_DRAWING_PROGRAM
constexpr const char* kDrawingProgram = FDIT_DRAWING_PROGRAM;
#define FDIT_DRAWS_TEXT(text) text
#else
constexpr const char* kDrawingProgram = "";
#define FDIT_DRAWS_TEXT(text) text " (not in this build: it was configured with -DFDIT_VIZ=OFF)"
#endif

struct Running {
  Program self = Program::kCore;
  std::vector<char*> argv;  // as main got it, null-terminated, for the hand-over
};
Running running;

const std::vector<CommandText> kCommands = {
    {"plan", "Plan on a scene with one planner and print the result", Program::kCore},
    {"render",
     FDIT_DRAWS_TEXT(
         "Draw one moment of a trace on a 2D slice: a query step, a batch, a time, the end"),
     Program::kDrawing},
    {"gallery",
     FDIT_DRAWS_TEXT("Plan (or reuse) every recipe's run, draw every figure, write DIR/index.html"),
     Program::kDrawing},
    {"inspect",
     FDIT_DRAWS_TEXT("Step through a trace in the Dear ImGui inspector: --screenshot OUT.png "
                     "draws it offscreen (no display needed); without it, the fdit-inspect "
                     "window opens"),
     Program::kDrawing},
    {"render3d",
     FDIT_DRAWS_TEXT("Draw a robot run (a trace) or scene in 3D, offscreen (OSMesa), to PNG"),
     Program::kDrawing},
    {"bench", "Run planners many times on scenes and print the paper's Table I statistics",
     Program::kCore},
    {"scene", "Work with scene files", Program::kCore},
    {"trace", "Inspect, check and convert trace files", Program::kCore},
};

const CommandText* findCommand(const std::string& name) {
  for (const CommandText& c : kCommands) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

// The command a command line asks for: its first word that is no option (fdit's own options,
// --help and --version, take no value).
const CommandText* chosenCommand(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') return findCommand(argv[i]);
  }
  return nullptr;
}

fs::path besideSelf(const char* name) {
  return fs::path(process::selfExecutable()).parent_path() / name;
}

int printError(const char* what) {
  std::cerr << "fdit: error: " << what << "\n";
  return 2;
}

}  // namespace

const std::vector<CommandText>& commandTexts() {
  return kCommands;
}

CLI::App* addCommand(CLI::App& app, const std::string& name) {
  const CommandText* c = findCommand(name);
  if (!c) throw std::logic_error("no command text for '" + name + "'");
  return app.add_subcommand(c->name, c->description);
}

std::string planningProgram() {
  return running.self == Program::kCore ? process::selfExecutable() : besideSelf("fdit").string();
}

void handOverToDrawing(const std::string& what) {
  if (*kDrawingProgram == '\0') {
    throw UsageError("fdit " + what +
                     " draws, and this build has no drawing commands (it was configured with "
                     "-DFDIT_VIZ=OFF)");
  }
  const fs::path program = besideSelf(kDrawingProgram);
  if (!fs::is_regular_file(program)) {
    throw UsageError("fdit " + what + " draws, which " + program.string() +
                     " does, and it is not there (build the fdit target, which makes both)");
  }
  execv(program.c_str(), running.argv.data());
  throw std::runtime_error("cannot start " + program.string() + ": " + std::strerror(errno));
}

int runProgram(Program self, const std::vector<CommandEntry>& commands, int argc, char** argv) {
  running.self = self;
  running.argv.assign(argv, argv + argc);
  running.argv.push_back(nullptr);
  CLI::App app{"fdit: plan with FDIT* and its baselines, trace every decision, draw the traces"};
  try {
    if (self == Program::kCore) {
      const CommandText* chosen = chosenCommand(argc, argv);
      if (chosen && chosen->program == Program::kDrawing) handOverToDrawing(chosen->name);
    }
    app.set_version_flag("--version", std::string("fdit ") + FDIT_VERSION);
    app.require_subcommand(1);
    for (const CommandText& c : kCommands) {
      bool own = false;
      for (const CommandEntry& e : commands) {
        if (e.name == c.name) {
          e.add(app);
          own = true;
        }
      }
      // fdit lists fdit-draw's commands too; choosing one never reaches the parser.
      if (!own && self == Program::kCore) app.add_subcommand(c.name, c.description);
    }
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command's own exit code (e.g. 130: bench was interrupted)
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0 (a command's own exit code, CLI::RuntimeError, stands above);
    // CLI11's parse errors (codes 100 and up) are usage errors: one line, exit code 2.
    if (e.get_exit_code() < 100) return app.exit(e);
    std::cerr << "fdit: error: " << e.what() << " (--help lists the options)\n";
    return 2;
  } catch (const InputError& e) {
    return printError(e.what());
  } catch (const UsageError& e) {
    return printError(e.what());
  } catch (const std::exception& e) {
    std::cerr << "fdit: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace fdit::cli
