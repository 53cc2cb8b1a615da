// Planner benchmarks, each a ratio measured in one run of this program:
//  1. core speed: our EIT*/FDIT* core on its own nearest-neighbour index vs the same core on
//     OMPL's GNAT (the structure OMPL's EIT* uses) — same seed and batches, so both make the
//     same decisions and the iterations-per-second ratio is the structure's doing;
//  2. tracing cost: no observer vs an observer that discards the records vs the trace writer at
//     summary and full detail, in every encoding.
// Every measurement runs in a child forked before any OMPL generator exists, so all children
// see the same random numbers; each is repeated and the median wall time kept.
//
//   fdit_bench_planner [--repeats R] [--batches B] [--quick] [--only speed|tracing]
#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "fdit/planners/registry.h"
#include "fdit/run/plan_run.h"
#include "fdit/scene/scene_file.h"
#include "fdit/trace/header.h"
#include "fdit/trace/trace_writer.h"

namespace {

using namespace fdit;

struct Outcome {
  double seconds = 0;
  unsigned long long iterations = 0;
  double cost = 0;
  unsigned long long bytes = 0;
};

// Runs `work` in a forked child; the child writes its outcome back through a pipe.
Outcome inChild(const std::function<Outcome()>& work) {
  int fds[2];
  if (pipe(fds) != 0) std::exit(1);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const Outcome o = work();
    if (write(fds[1], &o, sizeof o) != sizeof o) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  Outcome o;
  if (read(fds[0], &o, sizeof o) != sizeof o) std::fprintf(stderr, "a benchmark child failed\n");
  close(fds[0]);
  waitpid(pid, nullptr, 0);
  return o;
}

Outcome median(const std::function<Outcome()>& work, int repeats) {
  std::vector<Outcome> runs;
  for (int r = 0; r < repeats; ++r) runs.push_back(inChild(work));
  std::sort(runs.begin(), runs.end(),
            [](const Outcome& a, const Outcome& b) { return a.seconds < b.seconds; });
  return runs[runs.size() / 2];
}

class DiscardingObserver final : public trace::PlannerObserver {
 public:
  void onBatch(const trace::BatchEvent&) override {}
  void onQuery(const trace::QueryEvent&) override {}
  void onTree(const trace::TreeEvent&) override {}
  void onSolution(const trace::SolutionEvent&) override {}
  void onEnd(const trace::EndEvent&) override {}
};

// One run with --batches; `observe` may attach an observer (and return it to keep it alive).
Outcome run(const std::string& scene_file, const std::string& planner_name, unsigned batches,
            const std::vector<std::pair<std::string, std::string>>& params,
            const std::function<std::unique_ptr<trace::PlannerObserver>(
                const scene::Scene&, ompl::base::Planner&)>& observe) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto scene = std::make_shared<const scene::Scene>(scene::loadSceneFile(scene_file));
  run::OmplProblem problem = run::makeOmplProblem(scene);
  auto planner = planners::makePlanner(planner_name, problem.si);
  for (const auto& [k, v] : params) planners::setPlannerParameter(*planner, k, v);
  planners::setPlannerParameter(*planner, "max_batches", std::to_string(batches));
  std::unique_ptr<trace::PlannerObserver> observer;
  if (observe) observer = observe(*scene, *planner);
  const auto t0 = std::chrono::steady_clock::now();
  const run::RunResult r = run::runPlanner(problem, *planner, {1e9});
  observer.reset();  // closes a trace file: part of the cost
  Outcome o;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.cost = r.c_final.value_or(-1);
  std::map<std::string, std::string> progress;
  for (const auto& [name, prop] : planner->getPlannerProgressProperties()) progress[name] = prop();
  o.iterations = std::stoull(progress["iterations INTEGER"]);
  return o;
}

void coreSpeed(unsigned batches, int repeats) {
  std::printf("1. Core speed: own index vs OMPL GNAT, %u batches, median of %d\n", batches,
              repeats);
  std::printf("%-8s %-6s %12s %12s %10s %10s %8s  %s\n", "scene", "planner", "iters", "own it/s",
              "gnat it/s", "ratio", "cost", "same decisions");
  for (const char* scene : {"dw-r8", "dw-r16", "rr-r8", "rr-r16"}) {
    for (const char* planner : {"eit", "fdit"}) {
      const std::string file = std::string("scenes/") + scene + ".yaml";
      const Outcome own = median([&] { return run(file, planner, batches, {}, {}); }, repeats);
      const Outcome gnat = median(
          [&] {
            return run(file, planner, batches, {{"nn_index", "gnat"}}, {});
          },
          repeats);
      std::printf("%-8s %-6s %12llu %12.0f %10.0f %9.2fx %8.4f  %s\n", scene, planner,
                  own.iterations, own.iterations / own.seconds, gnat.iterations / gnat.seconds,
                  gnat.seconds / own.seconds, own.cost,
                  own.iterations == gnat.iterations && own.cost == gnat.cost ? "yes" : "NO");
    }
  }
}

void tracingCost(unsigned batches, int repeats) {
  std::printf(
      "\n2. Tracing cost: fdit, %u batches, median of %d, wall time relative to no observer\n",
      batches, repeats);
  const std::string dir = std::filesystem::temp_directory_path() / "fdit-bench-planner";
  std::filesystem::create_directories(dir);
  for (const char* scene : {"corridor-2d", "dw-r8", "dw-r16"}) {
    const std::string file = std::string("scenes/") + scene + ".yaml";
    const Outcome none = median([&] { return run(file, "fdit", batches, {}, {}); }, repeats);
    std::printf("%s: no observer %.3f s (%llu iterations)\n", scene, none.seconds, none.iterations);
    const Outcome discard = median(
        [&] {
          return run(file, "fdit", batches, {}, [](const scene::Scene&, ompl::base::Planner& p) {
            auto o = std::make_unique<DiscardingObserver>();
            planners::attachObserver(p, o.get());
            return std::unique_ptr<trace::PlannerObserver>(std::move(o));
          });
        },
        repeats);
    std::printf("  %-36s %6.3fx\n", "observer discarding full records",
                discard.seconds / none.seconds);
    for (const char* detail : {"summary", "full"}) {
      for (const char* ext : {".jsonl", ".jsonl.zst", ".fdtrace", ".fdtrace.zst"}) {
        const std::string path = dir + "/" + scene + "-" + detail + ext;
        const Outcome traced = median(
            [&] {
              return run(
                  file, "fdit", batches, {}, [&](const scene::Scene& s, ompl::base::Planner& p) {
                    trace::RunSettings settings{"fdit", planners::plannerParameters(p),
                                                static_cast<std::uint32_t>(ompl::RNG::getSeed()),
                                                1e9, batches};
                    trace::TraceWriterOptions options;
                    options.detail = trace::parseDetail(detail);
                    auto w = std::make_unique<trace::TraceWriter>(
                        path, trace::makeHeader(s, settings), options);
                    planners::attachObserver(p, w.get());
                    return std::unique_ptr<trace::PlannerObserver>(std::move(w));
                  });
            },
            repeats);
        const auto bytes = std::filesystem::file_size(path);
        std::printf("  %-8s %-13s %6.3fx  %10.1f KiB  %s\n", detail, ext,
                    traced.seconds / none.seconds, bytes / 1024.0,
                    traced.iterations == none.iterations ? "" : "(different run!)");
      }
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 3;
  unsigned batches = 20;
  bool quick = false;
  std::string only;  // empty: both parts
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) repeats = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--batches") && i + 1 < argc)
      batches = static_cast<unsigned>(std::atoi(argv[++i]));
    if (!std::strcmp(argv[i], "--quick")) quick = true;
  }
  if (quick) {
    repeats = 1;
    batches = 5;
  }
  if (!only.empty() && only != "speed" && only != "tracing") {
    std::fprintf(stderr, "fdit_bench_planner: --only takes speed or tracing, not '%s'\n",
                 only.c_str());
    return 2;
  }
  ompl::RNG::setSeed(1);  // before any generator: every child starts from here
  if (only != "tracing") coreSpeed(batches, repeats);
  if (only != "speed") tracingCost(batches, repeats);
  return 0;
}
