#pragma once

// `fdit COMMAND` is one entry point over two programs built side by side. `fdit` runs the
// commands that draw nothing (plan, scene, trace, bench) and loads nothing of Cairo, OSMesa or
// GL, so it starts in a few milliseconds; `fdit-draw` beside it runs the ones that draw
// (render, render3d, inspect, gallery, and bench with --plots). fdit hands a drawing command to
// fdit-draw by exec with its command line unchanged, so what the user sees (help, output,
// messages, exit code) is the drawing program's own, as if one program ran.

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace fdit::cli {

enum class Program { kCore, kDrawing };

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
// exit codes (2: usage or input, 1: an internal error, a command's own code above both). In
// fdit a drawing command goes to fdit-draw before anything is parsed; its name is still listed
// by --help.
int runProgram(Program self, const std::vector<CommandEntry>& commands, int argc, char** argv);

// The program that plans: what bench and the gallery start for their `fdit plan` children.
std::string planningProgram();

// Run this process's command line in fdit-draw instead (execv). Throws UsageError naming `what`
// when this build has no drawing program.
[[noreturn]] void handOverToDrawing(const std::string& what);

}  // namespace fdit::cli
