#pragma once

// `fdit COMMAND` is one entry point over three programs built side by side. `fdit` runs the
// commands that draw nothing (plan, scene, trace, bench) and loads nothing of Cairo, OSMesa or
// GL, so it starts in a few milliseconds; `fdit-draw` beside it runs the ones that draw in 2D
// through Cairo (render, gallery, and bench with --plots) and loads no OSMesa, GL or libLLVM;
// `fdit-draw3d` runs the ones that need OSMesa (render3d, inspect). A program hands a command
// that is not its own to the one that runs it by exec with the command line unchanged, so what
// the user sees (help, output, messages, exit code) is that program's own, as if one ran.

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace fdit::cli {

enum class Program { kCore, kDrawing, kDrawing3d };

struct CommandText {
  const char* name;
  const char* description;
  Program program;  // which of the two runs it
};

// Every command, in the order `fdit --help` lists them.
const std::vector<CommandText>& commandTexts();

// `name`'s subcommand in `app`, with its description from commandTexts().
CLI::App* addCommand(CLI::App& app, const std::string& name);

// A program's own commands: name and the function that registers it.
struct CommandEntry {
  std::string name;
  std::function<void(CLI::App&)> add;
};

// The whole of main: registers `self`'s commands, parses, runs the chosen one and maps errors to
// exit codes (2: usage or input, 1: an internal error, a command's own code above both). A
// command another program runs goes to it before anything is parsed (fdit's --help still lists
// every name).
int runProgram(Program self, const std::vector<CommandEntry>& commands, int argc, char** argv);

// The program that plans: what bench and the gallery start for their `fdit plan` children.
std::string planningProgram();

// The file of the program that runs `command` (a name in commandTexts()), beside this one, so
// that the gallery starts each drawing child in the right program without a hop. Throws
// UsageError when this build has no such program (-DFDIT_VIZ=OFF).
std::string programFor(const std::string& command);

// Run this process's command line in fdit-draw instead (execv). Throws UsageError naming `what`
// when this build has no drawing program.
[[noreturn]] void handOverToDrawing(const std::string& what);

}  // namespace fdit::cli
