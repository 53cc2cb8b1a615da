// Time per 1200 x 1200 slice frame, PNG and SVG, with a realistic frame: the 2D corridor with
// 3000 samples, the shortest-path tree over them and its path, and a query with 14 charges.
// Fonts are warmed by a first, untimed frame. Prints the median of several frames and the
// ratio to the goals (30 ms PNG, 10 ms SVG).
//
//   fdit_bench_render [--frames N] [--write DIR]
//
// --write DIR also writes the example figures (corridor steps, tree, R^8) into DIR to look at.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "slice/cairo_output.h"
#include "slice/examples/example_frames.h"
#include "slice/slice_figure.h"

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
  examples::ExampleParams busy;
  busy.samples = 3000;
  busy.k = 14;
  busy.tree = true;
  auto t0 = Clock::now();
  const SliceFrame frame = examples::corridorFrame(busy);
  std::printf(
      "frame: %zu samples, %zu tree edges, path of %zu, query with %zu charges (built in %.0f "
      "ms)\n",
      frame.samples.size(), frame.tree.size(), frame.path.size(),
      frame.currentStep()->charges.size(), msSince(t0));

  FigureOptions options;  // 1200 x 1200 px
  const auto draw = [&](Canvas& c, const SliceFigure& figure) { figure.draw(c); };
  {  // warm-up: fontconfig, glyph caches
    const SliceFigure figure(frame, options);
    std::ostringstream sink;
    writePng(sink, rasterise(figure.page(), 96, [&](Canvas& c) { draw(c, figure); }));
    writeSvg(sink, figure.page(), [&](Canvas& c) { draw(c, figure); });
  }
  // Each phase's wall and CPU time; the machine is shared, so CPU time is the steadier one.
  struct Phase {
    explicit Phase(const char* label) : name(label) {}
    const char* name;
    std::vector<double> wall, cpu;
  };
  Phase layout{"layout"}, raster{"PNG rasterise"}, encode{"PNG encode"}, png{"PNG frame"},
      svg{"SVG frame"};
  struct Stopwatch {
    Clock::time_point wall = Clock::now();
    double cpu = cpuMs();
    void into(Phase& p) const {
      p.wall.push_back(msSince(wall));
      p.cpu.push_back(cpuMs() - cpu);
    }
  };
  std::size_t png_bytes = 0, svg_bytes = 0;
  for (int i = 0; i < frames; ++i) {
    const Stopwatch frame_start;
    const SliceFigure figure(frame, options);
    frame_start.into(layout);
    const Stopwatch raster_start;
    const RasterImage image = rasterise(figure.page(), 96, [&](Canvas& c) { draw(c, figure); });
    raster_start.into(raster);
    const Stopwatch encode_start;
    std::ostringstream png_out;
    writePng(png_out, image);
    encode_start.into(encode);
    frame_start.into(png);
    png_bytes = png_out.str().size();

    const Stopwatch svg_start;
    const SliceFigure again(frame, options);
    std::ostringstream svg_out;
    writeSvg(svg_out, again.page(), [&](Canvas& c) { draw(c, again); });
    svg_start.into(svg);
    svg_bytes = svg_out.str().size();
  }
  std::printf("median of %d frames at 1200x1200 px (wall, CPU):\n", frames);
  for (const Phase* p : {&layout, &raster, &encode}) {
    std::printf("  %-14s %7.2f ms  %7.2f ms\n", p->name, median(p->wall), median(p->cpu));
  }
  std::printf("  %-14s %7.2f ms  %7.2f ms  goal 30 ms: CPU ratio %.2f  (%zu bytes)\n", png.name,
              median(png.wall), median(png.cpu), median(png.cpu) / 30.0, png_bytes);
  std::printf("  %-14s %7.2f ms  %7.2f ms  goal 10 ms: CPU ratio %.2f  (%zu bytes)\n", svg.name,
              median(svg.wall), median(svg.cpu), median(svg.cpu) / 10.0, svg_bytes);
  if (!write_dir.empty()) writeExamples(write_dir);
  return 0;
}
