// Time per 1200 x 1200 slice frame, PNG and SVG, with a realistic frame: the 2D corridor with
// 3000 samples, the shortest-path tree over them and its path, and a query with 14 charges.
// Fonts are warmed by a first, untimed frame. Prints the median of several frames and the
// ratio to the goals (30 ms PNG, 10 ms SVG); then the same for a Fig.-3-sized frame.
//
//   fdit_bench_render [--frames N] [--write DIR]
//
// --write DIR also writes the example figures (corridor steps, tree, R^8) into DIR to look at.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "fdit/common/output_file.h"
#include "fdit/viz/slice/cairo_output.h"
#include "fdit/viz/slice/examples/example_frames.h"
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

void writeExamples(const std::string& dir) {
  using namespace fdit::viz;
  const SliceFrame corridor = examples::corridorFrame();
  FigureOptions zoomed;
  zoomed.zoom = Zoom::kQuery;
  for (std::size_t s = 0; s < corridor.query->steps.size(); ++s) {
    SliceFrame at_step = corridor;
    at_step.step = s;
    const std::string base = dir + "/corridor-step" + std::to_string(s);
    writeSlicePng(at_step, zoomed, base + ".png");
    writeSliceSvg(at_step, zoomed, base + ".svg");
  }
  examples::ExampleParams with_tree;
  with_tree.tree = true;
  with_tree.query = false;
  writeSlicePng(examples::corridorFrame(with_tree), {}, dir + "/corridor-tree.png");
  examples::ExampleParams r8;
  r8.samples = 2000;
  r8.tree = true;
  const SliceFrame walls = examples::dividingWallsFrame(8, r8);
  writeSlicePng(walls, {}, dir + "/dw-r8-query.png");
  writeSliceSvg(walls, {}, dir + "/dw-r8-query.svg");
  examples::ExampleParams r16;
  r16.samples = 3000;
  SliceFrame high = examples::dividingWallsFrame(16, r16);
  high.title = "dividing walls in R^16";
  high.time = 0.042;
  writeSlicePng(high, {}, dir + "/dw-r16-query.png");
  std::printf("wrote the example figures to %s\n", dir.c_str());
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
  using namespace fdit::viz;
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("fdit-bench-render-" + std::to_string(getpid()));
  std::filesystem::create_directories(scratch);

  examples::ExampleParams busy;
  busy.samples = 3000;
  busy.k = 14;
  busy.tree = true;
  const auto t0 = Clock::now();
  const SliceFrame frame = examples::corridorFrame(busy);
  char title[200];
  std::snprintf(title, sizeof title,
                "busy frame: %zu samples, %zu tree edges, path of %zu, a query with %zu charges "
                "(built in %.0f ms)",
                frame.samples.size(), frame.tree.size(), frame.path.size(),
                frame.currentStep()->charges.size(), msSince(t0));
  timeFrames(title, frame, scratch.string(), frames);
  timeFrames("Fig. 3 frame: 403 samples, a query with 12 charges", examples::corridorFrame(),
             scratch.string(), frames);
  std::filesystem::remove_all(scratch);
  if (!write_dir.empty()) writeExamples(write_dir);
  return 0;
}
