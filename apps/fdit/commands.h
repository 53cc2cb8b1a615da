#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}
namespace fdit::bench {
struct BenchRun;
}

namespace fdit::cli {

// Each subcommand registers its options and the work to do when it is chosen. plan, scene,
// trace and bench are fdit's; render, gallery, inspect and render3d fdit-draw's (programs.h).
void addPlanCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addGalleryCommand(CLI::App& app);
void addInspectCommand(CLI::App& app);
void addRender3dCommand(CLI::App& app);
void addSceneCommand(CLI::App& app);
void addTraceCommand(CLI::App& app);

// Fig. 6 per problem from a campaign's runs into `dir` (only the rows labelled in `rows` when it
// names any).
using BenchPlotWriter = void (*)(const std::vector<bench::BenchRun>& runs, const std::string& dir,
                                 const std::vector<std::string>& rows);
// `fdit bench`, in both programs: with `plots` null (fdit), --plots hands the command line to
// fdit-draw, whose bench passes writeBenchPlots.
void addBenchCommand(CLI::App& app, BenchPlotWriter plots);
void writeBenchPlots(const std::vector<bench::BenchRun>& runs, const std::string& dir,
                     const std::vector<std::string>& rows);

}  // namespace fdit::cli
