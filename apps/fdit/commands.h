#pragma once

namespace CLI {
class App;
}

namespace fdit::cli {

// Each subcommand registers its options and the work to do when it is chosen.
void addPlanCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addGalleryCommand(CLI::App& app);
void addInspectCommand(CLI::App& app);
void addRender3dCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addSceneCommand(CLI::App& app);
void addTraceCommand(CLI::App& app);

}  // namespace fdit::cli
