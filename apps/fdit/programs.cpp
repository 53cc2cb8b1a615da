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

// FDIT_DRAWING_PROGRAM and FDIT_DRAWING_3D_PROGRAM (apps/fdit/CMakeLists.txt): the file names
// of fdit-draw and fdit-draw3d, or undefined when the build has neither (-DFDIT_VIZ=OFF).
#ifdef FDIT_DRAWING_PROGRAM
constexpr const char* kDrawingProgram = FDIT_DRAWING_PROGRAM;
constexpr const char* kDrawing3dProgram = FDIT_DRAWING_3D_PROGRAM;
#define FDIT_DRAWS_TEXT(text) text
#else
constexpr const char* kDrawingProgram = "";
constexpr const char* kDrawing3dProgram = "";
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
     Program::kDrawing3d},
    {"render3d",
     FDIT_DRAWS_TEXT("Draw a robot run (a trace) or scene in 3D, offscreen (OSMesa), to PNG"),
     Program::kDrawing3d},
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

const char* fileNameOf(Program program) {
  switch (program) {
    case Program::kCore:
      return "fdit";
    case Program::kDrawing:
      return kDrawingProgram;
    case Program::kDrawing3d:
      return kDrawing3dProgram;
  }
  return "";
}

bool isOwn(const std::vector<CommandEntry>& commands, const std::string& name) {
  for (const CommandEntry& e : commands) {
    if (e.name == name) return true;
  }
  return false;
}

// Runs this process's command line in `program` instead (execv); `what` names the command in
// the messages.
[[noreturn]] void handOver(Program program, const std::string& what) {
  const std::string name = fileNameOf(program);
  if (name.empty()) {
    throw UsageError("fdit " + what +
                     " draws, and this build has no drawing commands (it was configured with "
                     "-DFDIT_VIZ=OFF)");
  }
  const fs::path file = besideSelf(name.c_str());
  if (!fs::is_regular_file(file)) {
    throw UsageError("fdit " + what + " is run by " + file.string() +
                     ", and it is not there (build the fdit target, which makes all three)");
  }
  execv(file.c_str(), running.argv.data());
  throw std::runtime_error("cannot start " + file.string() + ": " + std::strerror(errno));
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

std::string programFor(const std::string& command) {
  const CommandText* c = findCommand(command);
  if (!c) throw std::logic_error("no command '" + command + "'");
  if (c->program == running.self) return process::selfExecutable();
  const std::string name = fileNameOf(c->program);
  if (name.empty()) throw UsageError("fdit " + command + " is not in this build");
  return besideSelf(name.c_str()).string();
}

void handOverToDrawing(const std::string& what) {
  handOver(Program::kDrawing, what);
}

int runProgram(Program self, const std::vector<CommandEntry>& commands, int argc, char** argv) {
  running.self = self;
  running.argv.assign(argv, argv + argc);
  running.argv.push_back(nullptr);
  CLI::App app{"fdit: plan with FDIT* and its baselines, trace every decision, draw the traces"};
  try {
    // Another program's command goes to it whole, before anything is parsed.
    const CommandText* chosen = chosenCommand(argc, argv);
    if (chosen && chosen->program != self && !isOwn(commands, chosen->name)) {
      handOver(chosen->program, chosen->name);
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
      // fdit lists the drawing programs' commands too; choosing one never reaches the parser.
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
