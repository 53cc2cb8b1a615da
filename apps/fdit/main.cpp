// fdit: the commands that draw nothing, and the one entry point of all of them (programs.h).
#include "commands.h"
#include "programs.h"

int main(int argc, char** argv) {
  using namespace fdit::cli;
  return runProgram(Program::kCore,
                    {{"plan", addPlanCommand},
                     {"bench", [](CLI::App& app) { addBenchCommand(app, nullptr); }},
                     {"scene", addSceneCommand},
                     {"trace", addTraceCommand}},
                    argc, argv);
}
