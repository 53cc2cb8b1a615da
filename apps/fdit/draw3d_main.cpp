// fdit-draw3d: the commands that need OSMesa (3D views, the inspector offscreen), started by
// fdit with the user's command line (programs.h).
#include "commands.h"
#include "programs.h"

int main(int argc, char** argv) {
  using namespace fdit::cli;
  return runProgram(Program::kDrawing3d,
                    {{"inspect", addInspectCommand}, {"render3d", addRender3dCommand}}, argc, argv);
}
