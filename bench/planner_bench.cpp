// Planner benchmarks, each a ratio measured in one run of this program, the two sides of every
// ratio run one after the other (A B A B ...) so that a change in the machine's load hits both
// alike; each line gives the median ratio over the pairs with its quartiles. `--help` lists
// the parts and options. Every run is a child forked before any OMPL generator exists, seeded
// as `fdit plan --seed S` seeds itself, so the same spec makes the same decisions every time.
#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench_child.h"
#include "fdit/planners/registry.h"
#include "fdit/run/plan_run.h"
#include "fdit/scene/scene_file.h"
#include "fdit/trace/header.h"
#include "fdit/trace/trace_writer.h"

namespace {

using namespace fdit;
using namespace fdit::bench_programs;
using Settings = std::vector<std::pair<std::string, std::string>>;

constexpr const char* kUsage = R"(usage: fdit_bench_planner [--only PART] [options]

Runs from the repository's top folder (it reads scenes/*.yaml). Parts (default: speed, tracing):
  speed      our EIT*/FDIT* core on its own nearest-neighbour index vs on OMPL's GNAT: the same
             decisions, so the ratio of iterations per second is the index's doing
  tracing    the cost of tracing: CPU, planner-thread CPU and wall time of a traced run over the
             same run untraced, per scene, planner and trace format (--batches, default 20)
  per-query  time per neighbour query (solve CPU / "nearest neighbour calls") of fdit and of
             the reference reading (variant=reference) over eit's, --batches 10, seeds 1..S
  overhead   time to the first solution, fdit / eit, seed by seed (RR instance (s-1) mod 10 + 1)

Options:
  --pairs N       interleaved pairs per ratio (default: 9; per-query 15)
  --batches B     batches a run (speed, tracing: 20; per-query: 10)
  --seed S        the seed of the speed and tracing runs (default 3)
  --seeds S       per-query and overhead: seeds 1..S (default 5; overhead 10)
  --scene NAME    scenes/NAME.yaml; repeat for several (each part has its own default list)
  --planner P     tracing: eit or fdit; repeat for both (default both)
  --format F      tracing: discard, summary, full, zst, jsonl, and full-bg, zst-bg, jsonl-bg
                  (written on the writer's thread; repeatable; default all)
  --quick         fewer pairs and batches: a smoke test, not a measurement
  --help          this text
)";

struct Options {
  std::string only;
  int pairs = 0;  // 0: the part's default
  unsigned batches = 0;
  unsigned seed = 3;
  unsigned seeds = 0;
  std::vector<std::string> scenes, planners, formats;
  bool quick = false;
};

int pairsOr(const Options& o, int fallback) {
  return o.quick ? 2 : (o.pairs > 0 ? o.pairs : fallback);
}
unsigned batchesOr(const Options& o, unsigned fallback) {
  return o.quick ? 3 : (o.batches > 0 ? o.batches : fallback);
}

class DiscardingObserver final : public trace::PlannerObserver {
 public:
  void onBatch(const trace::BatchEvent&) override {}
  void onQuery(const trace::QueryEvent&) override {}
  void onTree(const trace::TreeEvent&) override {}
  void onSolution(const trace::SolutionEvent&) override {}
  void onEnd(const trace::EndEvent&) override {}
};

// One planner run, as `fdit plan --scene scenes/NAME.yaml --planner P --seed S --batches B
// [--set ...] [--trace FILE]` makes it.
struct RunSpec {
  std::string scene;  // a name in scenes/
  std::string planner = "fdit";
  Settings settings;
  unsigned batches = 20;
  unsigned seed = 3;
  int instance = 0;
  std::string trace;  // empty: no observer; "discard": one that keeps nothing; else a file
  std::string detail = "full";
  bool background = false;  // the trace encoded and written on the writer's thread
  bool stop_at_first_solution = false;
};

RunSpec makeSpec(const std::string& scene, const std::string& planner, Settings settings,
                 unsigned batches, unsigned seed, int instance = 0) {
  RunSpec s;
  s.scene = scene;
  s.planner = planner;
  s.settings = std::move(settings);
  s.batches = batches;
  s.seed = seed;
  s.instance = instance;
  return s;
}

std::uint64_t progressCount(const ompl::base::Planner& planner, const std::string& name) {
  for (const auto& [key, property] : planner.getPlannerProgressProperties()) {
    if (key.rfind(name, 0) == 0) return std::strtoull(property().c_str(), nullptr, 10);
  }
  return 0;
}

Measured plan(const RunSpec& spec) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(spec.seed);  // before any OMPL object, as fdit plan does
  const std::string file = "scenes/" + spec.scene + ".yaml";
  const auto scene =
      std::make_shared<const scene::Scene>(scene::loadSceneFile(file, {spec.instance}));
  run::OmplProblem problem = run::makeOmplProblem(scene);
  auto planner = planners::makeConfiguredPlanner(spec.planner, problem.si, spec.settings,
                                                 spec.stop_at_first_solution ? 100 : spec.batches);
  run::RunLimits limits;
  limits.time = spec.stop_at_first_solution ? 600 : 1e9;
  limits.stop_at_first_solution = spec.stop_at_first_solution;
  Measured m;
  const ClockReading start = ClockReading::now();
  std::unique_ptr<trace::PlannerObserver> observer;
  if (spec.trace == "discard") {
    observer = std::make_unique<DiscardingObserver>();
  } else if (!spec.trace.empty()) {
    trace::TraceWriterOptions options;
    options.detail = trace::parseDetail(spec.detail);
    options.background = spec.background;
    const trace::RunSettings run{spec.planner, planners::plannerParameters(*planner), spec.seed,
                                 limits.time, spec.batches};
    observer =
        std::make_unique<trace::TraceWriter>(spec.trace, trace::makeHeader(*scene, run), options);
  }
  if (observer) planners::attachObserver(*planner, observer.get());
  const run::RunResult r = run::runPlanner(problem, *planner, limits);
  if (observer) planners::attachObserver(*planner, nullptr);
  observer.reset();  // closes a trace file: part of the cost
  setElapsed(start, ClockReading::now(), m);
  if (spec.stop_at_first_solution) m.wall = r.t_init.value_or(-1);
  m.cost = spec.stop_at_first_solution ? r.c_init.value_or(-1) : r.c_final.value_or(-1);
  m.iterations = progressCount(*planner, "iterations");
  m.queries = progressCount(*planner, "nearest neighbour calls");
  if (!spec.trace.empty() && spec.trace != "discard") {
    m.bytes = std::filesystem::file_size(spec.trace);
  }
  return m;
}

Measured planInChild(const RunSpec& spec) {
  return inChild([&] { return plan(spec); });
}

std::vector<std::string> orDefault(const std::vector<std::string>& given,
                                   std::vector<std::string> fallback) {
  return given.empty() ? fallback : given;
}

// ---- 1. the index ------------------------------------------------------------------------

void coreSpeed(const Options& o) {
  const int pairs = pairsOr(o, 5);
  const unsigned batches = batchesOr(o, 20);
  std::printf("1. Core speed: own index vs OMPL GNAT, %u batches, seed %u, %d pairs\n", batches,
              o.seed, pairs);
  std::printf("%-8s %-6s %10s %12s %12s  %-24s %8s  %s\n", "scene", "planner", "iters", "own it/s",
              "gnat it/s", "gnat/own time [q1-q3]", "cost", "same decisions");
  for (const std::string& scene : orDefault(o.scenes, {"dw-r8", "dw-r16", "rr-r8", "rr-r16"})) {
    for (const char* planner : {"eit", "fdit"}) {
      RunSpec own = makeSpec(scene, planner, {}, batches, o.seed);
      RunSpec gnat = own;
      gnat.settings = {{"nn_index", "gnat"}};
      std::vector<double> ratios, own_t, gnat_t;
      Measured a, b;
      for (int p = 0; p < pairs; ++p) {
        a = planInChild(own);
        b = planInChild(gnat);
        ratios.push_back(b.thread_cpu / a.thread_cpu);
        own_t.push_back(a.thread_cpu);
        gnat_t.push_back(b.thread_cpu);
      }
      std::printf("%-8s %-6s %10llu %12.0f %12.0f  %-24s %8.4f  %s\n", scene.c_str(), planner,
                  static_cast<unsigned long long>(a.iterations), a.iterations / medianOf(own_t),
                  b.iterations / medianOf(gnat_t), formatSpread(spreadOf(ratios)).c_str(), a.cost,
                  a.iterations == b.iterations && a.cost == b.cost ? "yes" : "NO");
    }
  }
}

// ---- 2. tracing --------------------------------------------------------------------------

struct TraceFormatCase {
  const char* name;
  const char* detail;
  const char* extension;  // empty: the discarding observer
  bool background = false;
};
constexpr TraceFormatCase kFormats[] = {{"discard", "full", ""},
                                        {"summary", "summary", ".fdtrace"},
                                        {"full", "full", ".fdtrace"},
                                        {"zst", "full", ".fdtrace.zst"},
                                        {"jsonl", "full", ".jsonl"},
                                        {"full-bg", "full", ".fdtrace", true},
                                        {"zst-bg", "full", ".fdtrace.zst", true},
                                        {"jsonl-bg", "full", ".jsonl", true}};

void tracingCost(const Options& o) {
  const int pairs = pairsOr(o, 9);
  const unsigned batches = batchesOr(o, 20);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("fdit-bench-planner-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::printf(
      "\n2. Tracing cost: traced / untraced, %u batches, seed %u, %d interleaved pairs a line;\n"
      "   CPU: the process (every thread); thread: the planner's thread; median [q1-q3]\n",
      batches, o.seed, pairs);
  std::printf("%-12s %-5s %-8s %-24s %-24s %-24s %10s\n", "scene", "plan", "format", "CPU",
              "thread CPU", "wall", "MiB");
  const std::vector<std::string> formats = orDefault(
      o.formats, {"discard", "summary", "full", "zst", "jsonl", "full-bg", "zst-bg", "jsonl-bg"});
  for (const std::string& scene : orDefault(o.scenes, {"dw-r8", "rr-r16", "corridor-2d"})) {
    for (const std::string& planner : orDefault(o.planners, {"eit", "fdit"})) {
      const RunSpec untraced = makeSpec(scene, planner, {}, batches, o.seed);
      double untraced_cpu = 0;
      for (const TraceFormatCase& f : kFormats) {
        if (std::find(formats.begin(), formats.end(), f.name) == formats.end()) continue;
        RunSpec traced = untraced;
        traced.detail = f.detail;
        traced.background = f.background;
        traced.trace = *f.extension ? (dir / (scene + "-" + planner + f.extension)).string()
                                    : std::string("discard");
        std::vector<double> cpu, thread, wall, base;
        Measured a, b;
        bool same = true;
        for (int p = 0; p < pairs; ++p) {
          a = planInChild(untraced);
          b = planInChild(traced);
          cpu.push_back(b.cpu / a.cpu);
          thread.push_back(b.thread_cpu / a.thread_cpu);
          wall.push_back(b.wall / a.wall);
          base.push_back(a.cpu);
          same = same && a.ok && b.ok && a.iterations == b.iterations && a.cost == b.cost;
        }
        untraced_cpu = medianOf(base);
        std::printf("%-12s %-5s %-8s %-24s %-24s %-24s %10.1f%s\n", scene.c_str(), planner.c_str(),
                    f.name, formatSpread(spreadOf(cpu)).c_str(),
                    formatSpread(spreadOf(thread)).c_str(), formatSpread(spreadOf(wall)).c_str(),
                    static_cast<double>(b.bytes) / (1 << 20), same ? "" : "  (different runs!)");
      }
      std::printf("%-12s %-5s untraced: %.3f s CPU (median)\n", scene.c_str(), planner.c_str(),
                  untraced_cpu);
    }
  }
  std::filesystem::remove_all(dir);
}

// ---- 3. per neighbour query --------------------------------------------------------------

void perQuery(const Options& o) {
  const int pairs = pairsOr(o, 15);
  const unsigned batches = batchesOr(o, 10);
  const unsigned seeds = o.seeds ? o.seeds : 5;
  std::printf(
      "\n3. Time per neighbour query (planner-thread CPU of the run / nearest neighbour calls),\n"
      "   over eit's; %u batches, seeds 1..%u in turn, %d interleaved triples (eit, fdit,\n"
      "   reference) a line; median [q1-q3]\n",
      batches, seeds, pairs);
  std::printf("%-8s %9s %9s %9s  %-24s %-24s\n", "scene", "eit us", "fdit us", "ref us",
              "fdit / eit", "reference / eit");
  for (const std::string& scene :
       orDefault(o.scenes, {"dw-r4", "dw-r8", "dw-r16", "rr-r4", "rr-r8", "rr-r16"})) {
    std::vector<double> fdit_ratio, ref_ratio, eit_us, fdit_us, ref_us;
    for (int p = 0; p < pairs; ++p) {
      const unsigned seed = static_cast<unsigned>(p) % seeds + 1;
      const Measured e = planInChild(makeSpec(scene, "eit", {}, batches, seed));
      const Measured f = planInChild(makeSpec(scene, "fdit", {}, batches, seed));
      const Measured r =
          planInChild(makeSpec(scene, "fdit", {{"variant", "reference"}}, batches, seed));
      if (!e.ok || !f.ok || !r.ok || !e.queries || !f.queries || !r.queries) continue;
      const double pe = e.thread_cpu / static_cast<double>(e.queries);
      const double pf = f.thread_cpu / static_cast<double>(f.queries);
      const double pr = r.thread_cpu / static_cast<double>(r.queries);
      eit_us.push_back(1e6 * pe);
      fdit_us.push_back(1e6 * pf);
      ref_us.push_back(1e6 * pr);
      fdit_ratio.push_back(pf / pe);
      ref_ratio.push_back(pr / pe);
    }
    std::printf("%-8s %9.1f %9.1f %9.1f  %-24s %-24s\n", scene.c_str(), medianOf(eit_us),
                medianOf(fdit_us), medianOf(ref_us), formatSpread(spreadOf(fdit_ratio)).c_str(),
                formatSpread(spreadOf(ref_ratio)).c_str());
  }
}

// ---- 4. FDIT*'s overhead to the first solution -------------------------------------------

void overhead(const Options& o) {
  const int pairs = pairsOr(o, 3);
  const unsigned seeds = o.seeds ? o.seeds : 10;
  std::printf(
      "\n4. FDIT* overhead: time to the first solution, fdit / eit, seeds 1..%u, each the "
      "median of %d interleaved pairs\n",
      seeds, pairs);
  std::printf("%-8s %9s %12s %12s %8s  %-22s %s\n", "scene", "solved", "eit t_init", "fdit t_init",
              "ratio", "per-seed ratio q1/med/q3", "eit / fdit c_init (median)");
  for (const std::string& scene :
       orDefault(o.scenes, {"dw-r4", "dw-r8", "dw-r16", "rr-r4", "rr-r8", "rr-r16"})) {
    std::vector<double> eit_t, fdit_t, ratios, eit_c, fdit_c;
    for (unsigned seed = 1; seed <= seeds; ++seed) {
      const scene::Scene probe = scene::loadSceneFile("scenes/" + scene + ".yaml");
      const int instance =
          probe.instance_count ? static_cast<int>((seed - 1) % probe.instance_count + 1) : 0;
      RunSpec eit = makeSpec(scene, "eit", {}, 0, seed, instance);
      eit.stop_at_first_solution = true;
      RunSpec fdit = eit;
      fdit.planner = "fdit";
      std::vector<double> e, f;
      double ec = -1, fc = -1;
      for (int r = 0; r < pairs; ++r) {
        const Measured a = planInChild(eit);
        const Measured b = planInChild(fdit);
        e.push_back(a.wall);
        f.push_back(b.wall);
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
    const Spread s = spreadOf(ratios);
    const double me = medianOf(eit_t), mf = medianOf(fdit_t);
    std::printf(
        "%-8s %4zu/%-4u %9.2f ms %9.2f ms %7.2fx  %5.2f / %5.2f / %5.2f       %.3f / %.3f\n",
        scene.c_str(), ratios.size(), seeds, me * 1e3, mf * 1e3, mf / me, s.q1, s.median, s.q3,
        medianOf(eit_c), medianOf(fdit_c));
  }
}

// Reads the options; returns 0 to go on, 1 after --help, 2 for a mistake.
int parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "fdit_bench_planner: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    auto number = [&](long lo) {
      const char* v = value();
      char* end = nullptr;
      const long n = std::strtol(v, &end, 10);
      if (*v == '\0' || *end != '\0' || n < lo) {
        std::fprintf(stderr, "fdit_bench_planner: %s takes a whole number from %ld, not '%s'\n",
                     a.c_str(), lo, v);
        std::exit(2);
      }
      return n;
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 1;
    } else if (a == "--only") {
      o.only = value();
    } else if (a == "--pairs" || a == "--repeats") {  // --repeats: the old name
      o.pairs = static_cast<int>(number(1));
    } else if (a == "--batches") {
      o.batches = static_cast<unsigned>(number(1));
    } else if (a == "--seed") {
      o.seed = static_cast<unsigned>(number(0));
    } else if (a == "--seeds") {
      o.seeds = static_cast<unsigned>(number(1));
    } else if (a == "--scene") {
      o.scenes.emplace_back(value());
    } else if (a == "--planner") {
      o.planners.emplace_back(value());
    } else if (a == "--format") {
      o.formats.emplace_back(value());
    } else if (a == "--quick") {
      o.quick = true;
    } else {
      std::fprintf(stderr, "fdit_bench_planner: unknown option '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (!o.only.empty() && o.only != "speed" && o.only != "tracing" && o.only != "per-query" &&
      o.only != "overhead") {
    std::fprintf(stderr,
                 "fdit_bench_planner: --only takes speed, tracing, per-query or overhead, not "
                 "'%s'\n",
                 o.only.c_str());
    return 2;
  }
  for (const std::string& f : o.formats) {
    bool known = false;
    for (const TraceFormatCase& c : kFormats) known = known || f == c.name;
    if (!known) {
      std::fprintf(stderr,
                   "fdit_bench_planner: --format takes discard, summary, full, zst or jsonl, not "
                   "'%s'\n",
                   f.c_str());
      return 2;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const int r = parse(argc, argv, o)) return r == 1 ? 0 : r;
  if (!std::filesystem::exists("scenes/dw-r8.yaml")) {
    std::fprintf(stderr, "fdit_bench_planner: run it from the repository's top folder\n");
    return 2;
  }
  if (o.only.empty() || o.only == "speed") coreSpeed(o);
  if (o.only.empty() || o.only == "tracing") tracingCost(o);
  if (o.only == "per-query") perQuery(o);
  if (o.only == "overhead") overhead(o);
  return 0;
}
