#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.h"
#include "fdit/common/input_error.h"
#include "fdit/common/usage_error.h"

int main(int argc, char** argv) {
  CLI::App app{"fdit: plan with FDIT* and its baselines, trace every decision, draw the traces"};
  app.set_version_flag("--version", std::string("fdit ") + FDIT_VERSION);
  app.require_subcommand(1);
  fdit::cli::addPlanCommand(app);
  fdit::cli::addRenderCommand(app);
  fdit::cli::addGalleryCommand(app);
  fdit::cli::addInspectCommand(app);
  fdit::cli::addRender3dCommand(app);
  fdit::cli::addBenchCommand(app);
  fdit::cli::addSceneCommand(app);
  fdit::cli::addTraceCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command's own exit code (e.g. 130: bench was interrupted)
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0 (a command's own exit code, CLI::RuntimeError, stands above);
    // CLI11's parse errors (codes 100 and up) are usage errors: one line, exit code 2.
    if (e.get_exit_code() < 100) return app.exit(e);
    std::cerr << "fdit: error: " << e.what() << " (--help lists the options)\n";
    return 2;
  } catch (const fdit::InputError& e) {
    std::cerr << "fdit: error: " << e.what() << "\n";
    return 2;
  } catch (const fdit::UsageError& e) {
    std::cerr << "fdit: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fdit: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
