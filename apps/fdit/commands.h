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

// The problems of some runs, in the order they first appear: one plot (and log) each.
std::vector<std::string> problemsOf(const std::vector<bench::BenchRun>& runs);
// The plots of one problem, DIR/fig6-PROBLEM.EXT: named by writeBenchPlots, and by bench's
// output check before any run starts.
std::string benchPlotPath(const std::string& dir, const std::string& problem, const char* ext);
inline constexpr const char* kBenchPlotExtensions[] = {".png", ".svg", ".pdf"};

}  // namespace fdit::cli
