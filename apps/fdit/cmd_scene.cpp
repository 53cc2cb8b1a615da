#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>

#include "commands.h"
#include "fdit/cli/number_checks.h"
#include "fdit/common/rng.h"
#include "fdit/robot/robot_task.h"
#include "fdit/scene/scene_checkers.h"
#include "fdit/scene/scene_file.h"
#include "programs.h"

namespace fdit::cli {
namespace {

struct SceneCheckOptions {
  std::string file;
  int instance = 0;
  int samples = 100000;
};

void runSceneCheck(const SceneCheckOptions& o) {
  // Loading already checks everything a scene can get wrong; this reports what it found.
  const scene::Scene s = scene::loadSceneFile(o.file, {o.instance});
  const auto checker = scene::makeStateChecker(s);
  StableRng rng(12345);
  std::vector<double> q(s.dimension);
  // The estimate is bounded in time as a run is: a world of many boxes (a robot's most of all,
  // each state a collision test of every link) stops at the budget with what it has.
  constexpr double kBudgetSeconds = 5;
  const auto stop = std::chrono::steady_clock::now() +
                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                        std::chrono::duration<double>(kBudgetSeconds));
  int free = 0, drawn = 0;
  for (; drawn < o.samples; ++drawn) {
    if (drawn % 256 == 255 && std::chrono::steady_clock::now() >= stop) break;
    for (std::size_t a = 0; a < s.dimension; ++a) q[a] = rng.uniform(s.lower[a], s.upper[a]);
    free += checker->isValid(q.data()) ? 1 : 0;
  }
  auto vec = [](const std::vector<double>& v) {
    std::ostringstream out;
    out << "(";
    for (std::size_t i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
    return out.str() + ")";
  };
  std::cout << o.file << ": ok\n"
            << "  name           " << s.name << "\n"
            << "  dimension      " << s.dimension << "\n";
  if (s.robot) {
    // A robot world: its bodies are the task's, not box obstacles of R^n.
    const robot::RobotTask& t = *s.robot;
    std::size_t collision = 0;
    for (const robot::Link& l : t.model.links()) collision += l.collision.size();
    std::cout << "  robot          " << t.model.name() << ": " << t.model.dof() << " joints, "
              << t.model.links().size() << " links (" << collision << " collision primitives)\n"
              << "  world boxes    " << t.world.size() << "\n";
    if (t.carried) {
      std::cout << "  carried box    " << t.carried->label << " " << t.carried->size.x() << " x "
                << t.carried->size.y() << " x " << t.carried->size.z() << " m on "
                << t.carried->link << "\n";
    }
  } else {
    std::cout << "  boxes          " << s.obstacles.size() << "\n";
  }
  if (s.instance_count) {
    std::cout << "  instance       " << s.instance << " of " << s.instance_count << "\n";
  }
  std::cout << "  start          " << vec(s.start) << " valid\n"
            << "  goal           " << vec(s.goal) << " valid, tolerance " << s.goal_tolerance
            << "\n"
            << "  resolution     " << s.resolution << "\n"
            << "  time limit     " << s.time_limit << " s\n"
            << "  free fraction  " << static_cast<double>(free) / drawn << " (estimated from "
            << drawn << " uniform samples";
  if (drawn < o.samples) {
    std::cout << " of the " << o.samples << " asked for: the estimate's " << kBudgetSeconds
              << " s ran out";
  }
  std::cout << ")\n";
}

}  // namespace

void addSceneCommand(CLI::App& app) {
  CLI::App* scene = addCommand(app, "scene");
  scene->require_subcommand(1);
  auto o = std::make_shared<SceneCheckOptions>();
  CLI::App* check = scene->add_subcommand("check", "Load and check a scene, print a summary");
  check->add_option("file", o->file, "Scene file")->required();
  check->add_option("--instance", o->instance, "Generator instance, 1..N")
      ->check(cli::wholeNumber(1, std::numeric_limits<int>::max()));
  check
      ->add_option("--samples", o->samples,
                   "Samples for the free-fraction estimate (it stops after 5 s with those drawn)")
      ->check(cli::wholeNumber(1, 100'000'000))
      ->capture_default_str();
  check->callback([o] { runSceneCheck(*o); });
}

}  // namespace fdit::cli
