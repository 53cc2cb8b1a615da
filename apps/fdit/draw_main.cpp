// fdit-draw: the commands that draw in 2D, started by fdit with the user's command line
// (programs.h).
#include "commands.h"
#include "programs.h"

int main(int argc, char** argv) {
  using namespace fdit::cli;
  return runProgram(Program::kDrawing,
                    {{"render", addRenderCommand},
                     {"gallery", addGalleryCommand},
                     {"bench", [](CLI::App& app) { addBenchCommand(app, writeBenchPlots); }}},
                    argc, argv);
}
