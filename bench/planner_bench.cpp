// Planner benchmarks, each a ratio measured in one run of this program:
//  1. core speed: our EIT*/FDIT* core on its own nearest-neighbour index vs the same core on
//     OMPL's GNAT (the structure OMPL's EIT* uses) — same seed and batches, so both make the
//     same decisions and the iterations-per-second ratio is the structure's doing;
//  2. tracing cost: no observer vs an observer that discards the records vs the trace writer at
//     summary and full detail, in every encoding;
//  3. FDIT*'s overhead: time to the first solution of `fdit` (the paper's reading) against
//     `eit` on the Table I problems, seed by seed, the two planners' runs interleaved (eit,
//     fdit, eit, fdit, ...) so that a change in the machine's load hits both alike. Run seed s
//     uses RR instance ((s - 1) mod 10) + 1, as `fdit bench` does. The run stops at its first
//     solution, so under `valgrind --tool=callgrind --toggle-collect='*ForceInformedTrees::solve*'`
//     each child's profile counts the instructions to the first solution.
// Every measurement runs in a child forked before any OMPL generator exists, so all children
// see the same random numbers; each is repeated and the median wall time kept.
//
//   fdit_bench_planner [--repeats R] [--batches B] [--quick] [--only speed|tracing|overhead]
//                      [--seeds S] [--scene NAME]...   (3: seeds 1..S, default 10; the scenes)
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

// One run to its first solution (or the batch cap): t_init in `seconds`, c_init in `cost`.
Outcome firstSolution(const std::string& scene_name, const std::string& planner_name,
                      unsigned seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(seed);
  const std::string file = "scenes/" + scene_name + ".yaml";
  const scene::Scene probe = scene::loadSceneFile(file);
  const int instance =
      probe.instance_count ? static_cast<int>((seed - 1) % probe.instance_count + 1) : 0;
  const auto scene = std::make_shared<const scene::Scene>(scene::loadSceneFile(file, {instance}));
  run::OmplProblem problem = run::makeOmplProblem(scene);
  auto planner = planners::makePlanner(planner_name, problem.si);
  planners::setPlannerParameter(*planner, "max_batches", "100");
  run::RunLimits limits;
  limits.time = 600;
  limits.stop_at_first_solution = true;
  const run::RunResult r = run::runPlanner(problem, *planner, limits);
  Outcome o;
  o.seconds = r.t_init.value_or(-1);
  o.cost = r.c_init.value_or(-1);
  return o;
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

// The q-quantile of sorted values, linear between ranks.
double quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(at);
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (at - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

void overhead(unsigned seeds, int repeats, const std::vector<std::string>& scenes) {
  std::printf(
      "\n3. FDIT* overhead: time to the first solution, fdit / eit, seeds 1..%u, each the "
      "median of %d interleaved runs\n",
      seeds, repeats);
  std::printf("%-8s %8s %8s %10s %10s %7s  %-22s %s\n", "scene", "solved", "", "eit t_init",
              "fdit t_init", "ratio", "per-seed ratio q1/med/q3", "eit / fdit c_init (median)");
  for (const std::string& scene : scenes) {
    std::vector<double> eit_t, fdit_t, ratios, eit_c, fdit_c;
    for (unsigned seed = 1; seed <= seeds; ++seed) {
      std::vector<double> e, f;
      double ec = -1, fc = -1;
      for (int r = 0; r < repeats; ++r) {
        const Outcome a = inChild([&] { return firstSolution(scene, "eit", seed); });
        const Outcome b = inChild([&] { return firstSolution(scene, "fdit", seed); });
        e.push_back(a.seconds);
        f.push_back(b.seconds);
        ec = a.cost;
        fc = b.cost;
      }
      if (ec < 0 || fc < 0) continue;  // unsolved within the batch cap: no time to compare
      eit_t.push_back(medianOf(e));
      fdit_t.push_back(medianOf(f));
      ratios.push_back(fdit_t.back() / eit_t.back());
      eit_c.push_back(ec);
      fdit_c.push_back(fc);
    }
    if (ratios.empty()) {
      std::printf("%-8s   0/%-4u no seed solved by both\n", scene.c_str(), seeds);
      continue;
    }
    std::vector<double> sorted = ratios;
    std::sort(sorted.begin(), sorted.end());
    const double me = medianOf(eit_t), mf = medianOf(fdit_t);
    std::printf(
        "%-8s %4zu/%-4u %8s %8.2f ms %8.2f ms %6.2fx  %5.2f / %5.2f / %5.2f       %.3f / %.3f\n",
        scene.c_str(), ratios.size(), seeds, "", me * 1e3, mf * 1e3, mf / me,
        quantile(sorted, 0.25), quantile(sorted, 0.5), quantile(sorted, 0.75), medianOf(eit_c),
        medianOf(fdit_c));
  }
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 3;
  unsigned batches = 20;
  bool quick = false;
  std::string only;  // empty: parts 1 and 2
  unsigned seeds = 10;
  std::vector<std::string> scenes;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    if (!std::strcmp(argv[i], "--seeds") && i + 1 < argc)
      seeds = static_cast<unsigned>(std::atoi(argv[++i]));
    if (!std::strcmp(argv[i], "--scene") && i + 1 < argc) scenes.emplace_back(argv[++i]);
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) repeats = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--batches") && i + 1 < argc)
      batches = static_cast<unsigned>(std::atoi(argv[++i]));
    if (!std::strcmp(argv[i], "--quick")) quick = true;
  }
  if (quick) {
    repeats = 1;
    batches = 5;
  }
  if (!only.empty() && only != "speed" && only != "tracing" && only != "overhead") {
    std::fprintf(stderr, "fdit_bench_planner: --only takes speed, tracing or overhead, not '%s'\n",
                 only.c_str());
    return 2;
  }
  if (seeds < 1) {
    std::fprintf(stderr, "fdit_bench_planner: --seeds takes a number from 1\n");
    return 2;
  }
  if (only == "overhead") {  // each child seeds its own generators
    if (scenes.empty()) scenes = {"dw-r4", "dw-r8", "dw-r16", "rr-r4", "rr-r8", "rr-r16"};
    overhead(seeds, repeats, scenes);
    return 0;
  }
  ompl::RNG::setSeed(1);  // before any generator: every child starts from here
  if (only != "tracing") coreSpeed(batches, repeats);
  if (only != "speed") tracingCost(batches, repeats);
  return 0;
}
