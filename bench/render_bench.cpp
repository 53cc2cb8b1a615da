// Time per 1200 x 1200 slice frame, PNG and SVG, on frames of real FDIT* runs on the 2D corridor:
// a busy one (after 12 batches: some 3000 samples, the forward tree and its path, the informed
// set, and the query of the last batch whose Phi falls most, with some 30 charges) and a
// Fig.-3-sized one (after two batches: some 400 samples, the run's query whose Phi falls most).
// Each run is what `fdit plan --planner fdit --seed S --batches B --trace FILE` makes, planned
// in a child process so that its random numbers start from the seed as the command's do; its
// frames are what `fdit render FILE --pick max-phi-drop` (or `--query N`) draws. Fonts are
// warmed by a first, untimed frame. Prints the median of several frames and the ratio to the
// goals (30 ms PNG, 10 ms SVG).
//
//   fdit_bench_render [--frames N] [--write DIR]     (run from the repository root)
//
// --write DIR also writes example figures into DIR to look at: the busy frame, the Fig.-3
// query's steps (zoomed), the busy run's final state, and queries of short dw-r8 / dw-r16 runs.

#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "fdit/common/output_file.h"
#include "fdit/planners/registry.h"
#include "fdit/run/plan_run.h"
#include "fdit/scene/scene_file.h"
#include "fdit/trace/header.h"
#include "fdit/trace/trace_writer.h"
#include "fdit/viz/render/render_request.h"
#include "fdit/viz/replay/query_pick.h"
#include "fdit/viz/replay/trace_frames.h"
#include "fdit/viz/slice/cairo_output.h"
#include "fdit/viz/slice/slice_figure.h"

namespace {

using Clock = std::chrono::steady_clock;
using fdit::viz::Canvas;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Process CPU time, ms: unlike wall time it does not grow when other jobs share the cores.
double cpuMs() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

// One deterministic FDIT* run: `fdit plan --scene SCENE --planner fdit --seed SEED --batches
// BATCHES`, with a time bound the batches end well before.
struct Run {
  const char* scene;
  std::uint32_t seed;
  unsigned batches;
};
constexpr Run kBusyRun{"scenes/corridor-2d.yaml", 1, 12};
constexpr Run kFig3Run{"scenes/corridor-2d.yaml", 1, 2};  // the scene's "two batches of 200"
constexpr Run kR8Run{"scenes/dw-r8.yaml", 1, 3};
constexpr Run kR16Run{"scenes/dw-r16.yaml", 1, 3};
constexpr double kTimeBound = 60;  // s
// How the frames' queries are found: refined ones, whose Phi falls the most.
constexpr fdit::viz::PickRule kPick = fdit::viz::PickRule::kMaxPhiDrop;

// Plans `run` and writes its full trace to `path`, as cmd_plan.cpp does.
void planInto(const Run& run, const std::string& path) {
  using namespace fdit;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(run.seed);  // before any OMPL object: every generator derives from it
  const auto scene = std::make_shared<const scene::Scene>(scene::loadSceneFile(run.scene));
  const run::OmplProblem problem = run::makeOmplProblem(scene);
  const auto planner = planners::makePlanner("fdit", problem.si);
  planners::setPlannerParameter(*planner, "max_batches", std::to_string(run.batches));
  const trace::RunSettings settings{"fdit", planners::plannerParameters(*planner), run.seed,
                                    kTimeBound, run.batches};
  trace::TraceWriter writer(path, trace::makeHeader(*scene, settings));
  planners::attachObserver(*planner, &writer);
  run::runPlanner(problem, *planner, {kTimeBound});
  planners::attachObserver(*planner, nullptr);
  writer.close();
}

// planInto() in a child forked before this process makes any OMPL object, so every run starts
// from its own seed whatever ran before it. Returns the trace's path; throws when the run fails.
std::string planned(const Run& run, const std::filesystem::path& dir) {
  const std::string scene = std::filesystem::path(run.scene).stem().string();
  const std::string path = (dir / (scene + "-s" + std::to_string(run.seed) + "-b" +
                                   std::to_string(run.batches) + ".fdtrace"))
                               .string();
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      planInto(run, path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fdit_bench_render: planning on %s: %s\n", run.scene, e.what());
      _exit(1);
    }
    _exit(0);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    throw std::runtime_error(std::string("the run on ") + run.scene +
                             " failed (run from the repository root)");
  }
  return path;
}

// The query of the trace's last batch that kPick scores best (the first of equals): one asked
// when the run holds nearly all its samples. pickQuery() looks at the whole run, where the best
// is often in an early batch.
std::uint64_t pickInLastBatch(fdit::viz::TraceFrames& frames) {
  using namespace fdit;
  const std::uint32_t last = frames.index().batchNumbers().back();
  trace::IndexedTrace& t = frames.trace();
  t.seekBatch(last);
  trace::RecordKey key;
  trace::Record record;
  std::optional<std::uint64_t> best;
  double best_score = 0;
  while (t.reader().advance(key)) {
    if (key.type != trace::EventType::kQuery || key.batch != last) continue;
    t.reader().decode(record);
    const auto score = viz::pickScore(kPick, std::get<trace::QueryEvent>(record.event));
    if (score && (!best || *score > best_score)) {
      best = key.query;
      best_score = *score;
    }
  }
  if (!best) {
    throw std::runtime_error(frames.path() + " has no refined query in batch " +
                             std::to_string(last));
  }
  return *best;
}

// What `fdit render TRACE --query N` draws, or without N `--pick max-phi-drop`: the state
// before the query, at its chosen step.
fdit::viz::SliceFrame queryFrame(fdit::viz::TraceFrames& frames,
                                 std::optional<std::uint64_t> query = std::nullopt) {
  fdit::viz::RenderRequest request;
  request.trace = frames.path();
  request.moment = fdit::viz::Moment::Kind::kQuery;
  if (query) {
    request.query = query;
  } else {
    request.pick = kPick;
  }
  return fdit::viz::requestedFrame(frames, request);
}

std::string describe(const Run& run) {
  return std::filesystem::path(run.scene).stem().string() + ", seed " + std::to_string(run.seed) +
         ", " + std::to_string(run.batches) + " batches";
}

// The R^8 and R^16 figures come from `r8_trace` and `r16_trace`.
void writeExamples(const std::string& dir, const fdit::viz::SliceFrame& busy,
                   const fdit::viz::SliceFrame& fig3, fdit::viz::TraceFrames& busy_frames,
                   const std::string& r8_trace, const std::string& r16_trace) {
  using namespace fdit::viz;
  std::filesystem::create_directories(dir);
  writeSlicePng(busy, {}, dir + "/corridor-busy.png");
  FigureOptions zoomed;
  zoomed.zoom = Zoom::kQuery;
  for (std::size_t s = 0; s < fig3.query->steps.size(); ++s) {
    SliceFrame at_step = fig3;
    at_step.step = s;
    const std::string base = dir + "/corridor-step" + std::to_string(s);
    writeSlicePng(at_step, zoomed, base + ".png");
    writeSliceSvg(at_step, zoomed, base + ".svg");
  }
  writeSlicePng(busy_frames.frame(Moment::final()), {}, dir + "/corridor-tree.png");

  TraceFrames r8(r8_trace);
  const SliceFrame walls = queryFrame(r8);
  writeSlicePng(walls, {}, dir + "/dw-r8-query.png");
  writeSliceSvg(walls, {}, dir + "/dw-r8-query.svg");
  TraceFrames r16(r16_trace);
  SliceFrame high = queryFrame(r16);
  high.title = "dividing walls in R^16";
  writeSlicePng(high, {}, dir + "/dw-r16-query.png");
  std::printf("wrote the example figures to %s: %s (busy), %s (Fig. 3), %s, %s\n", dir.c_str(),
              describe(kBusyRun).c_str(), describe(kFig3Run).c_str(), describe(kR8Run).c_str(),
              describe(kR16Run).c_str());
}

// Each phase's wall and CPU time; the machine is shared, so CPU time is the steadier one.
struct Phase {
  explicit Phase(const char* label) : name(label) {}
  const char* name;
  std::vector<double> wall, cpu;
};

struct Stopwatch {
  Clock::time_point wall = Clock::now();
  double cpu = cpuMs();
  void into(Phase& p) const {
    p.wall.push_back(msSince(wall));
    p.cpu.push_back(cpuMs() - cpu);
  }
};

// Times `frames` frames of `frame`, each written as a PNG and an SVG file in `dir`, as
// writeSlicePng / writeSliceSvg do it, with the PNG split into its two halves.
void timeFrames(const char* title, const fdit::viz::SliceFrame& frame, const std::string& dir,
                int frames) {
  using namespace fdit::viz;
  const FigureOptions options;  // 1200 x 1200 px
  const std::string png_path = dir + "/frame.png", svg_path = dir + "/frame.svg";
  {  // warm-up: fontconfig, glyph caches
    writeSlicePng(frame, options, png_path);
    writeSliceSvg(frame, options, svg_path);
  }
  Phase layout{"layout"}, raster{"PNG rasterise"}, encode{"PNG encode+write"}, png{"PNG frame"},
      svg{"SVG frame"};
  for (int i = 0; i < frames; ++i) {
    const Stopwatch frame_start;
    const SliceFigure figure(frame, options);
    frame_start.into(layout);
    const Stopwatch raster_start;
    const RasterImage image = rasterise(figure.page(), 96, [&](Canvas& c) { figure.draw(c); });
    raster_start.into(raster);
    const Stopwatch encode_start;
    {
      fdit::OutputFile out(png_path);
      writePng(out.stream(), image);
      out.commit();
    }
    encode_start.into(encode);
    frame_start.into(png);

    const Stopwatch svg_start;
    writeSliceSvg(frame, options, svg_path);
    svg_start.into(svg);
  }
  std::printf("%s\n  median of %d frames at 1200x1200 px     wall        CPU\n", title, frames);
  for (const Phase* p : {&layout, &raster, &encode}) {
    std::printf("  %-18s %16.2f ms %7.2f ms\n", p->name, median(p->wall), median(p->cpu));
  }
  std::printf("  %-18s %16.2f ms %7.2f ms  goal 30 ms: CPU ratio %.2f  (%ju bytes)\n", png.name,
              median(png.wall), median(png.cpu), median(png.cpu) / 30.0,
              static_cast<std::uintmax_t>(std::filesystem::file_size(png_path)));
  std::printf("  %-18s %16.2f ms %7.2f ms  goal 10 ms: CPU ratio %.2f  (%ju bytes)\n", svg.name,
              median(svg.wall), median(svg.cpu), median(svg.cpu) / 10.0,
              static_cast<std::uintmax_t>(std::filesystem::file_size(svg_path)));
}

// The runs, the timed frames and, with a `write_dir`, the example figures; scratch files in
// `scratch`.
void bench(int frames, const std::string& write_dir, const std::filesystem::path& scratch) {
  using namespace fdit::viz;
  // Every run first, before this process draws anything.
  const auto t0 = Clock::now();
  const std::string busy_trace = planned(kBusyRun, scratch);
  const double plan_ms = msSince(t0);
  const std::string fig3_trace = planned(kFig3Run, scratch);
  std::string r8_trace, r16_trace;
  if (!write_dir.empty()) {
    r8_trace = planned(kR8Run, scratch);
    r16_trace = planned(kR16Run, scratch);
  }
  const auto t1 = Clock::now();
  TraceFrames busy_frames(busy_trace);
  const SliceFrame busy = queryFrame(busy_frames, pickInLastBatch(busy_frames));
  char title[300];
  std::snprintf(title, sizeof title,
                "busy frame: %zu samples, %zu tree edges, path of %zu, a query with %zu charges "
                "(%s: planned in %.0f ms, replayed in %.0f ms)",
                busy.samples.size(), busy.tree.size(), busy.path.size(),
                busy.currentStep()->charges.size(), describe(kBusyRun).c_str(), plan_ms,
                msSince(t1));
  timeFrames(title, busy, scratch.string(), frames);

  TraceFrames fig3_frames(fig3_trace);
  const SliceFrame fig3 = queryFrame(fig3_frames);
  std::snprintf(title, sizeof title,
                "Fig. 3 frame: %zu samples, a query with %zu charges in %zu steps (%s)",
                fig3.samples.size(), fig3.currentStep()->charges.size(), fig3.query->steps.size(),
                describe(kFig3Run).c_str());
  timeFrames(title, fig3, scratch.string(), frames);
  if (!write_dir.empty()) writeExamples(write_dir, busy, fig3, busy_frames, r8_trace, r16_trace);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 15;
  std::string write_dir;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      frames = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--write") == 0 && i + 1 < argc) {
      write_dir = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--frames N] [--write DIR]\n", argv[0]);
      return 2;
    }
  }
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("fdit-bench-render-" + std::to_string(getpid()));
  std::filesystem::create_directories(scratch);
  int status = 0;
  try {
    bench(frames, write_dir, scratch);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fdit_bench_render: %s\n", e.what());
    status = 1;
  }
  std::filesystem::remove_all(scratch);
  return status;
}
