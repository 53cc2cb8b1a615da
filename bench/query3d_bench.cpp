// A query step in 3D, timed: `fdit render3d --pick most-steps` at 1024x768 with supersample 2
// (build the view, rasterise, compose caption, legend and bars, encode the PNG in memory;
// each stage timed, and the frame again in a new OSMesa context as each `fdit render3d`
// process draws it: context, shader compilation and the JIT's code for each state), and the
// inspector at 1600x1000 with its 3D view on, in frames that rasterise the 3D picture anew (the
// pointer drags the camera round) and in frames that show it again unchanged. The inspector
// reuses its picture while the camera stays, and a drag's turn is drawn the frame after the
// pointer moved, so the frames are told apart by whether the 3D view rasterised in them, not
// by the input. Budgets (issue 19): 200 ms a query frame, 50 ms an inspector frame. The kinds
// of frame alternate (ABCABC...), `repeats` rounds; medians and the spread (min..max).
//
//   fdit_bench_query3d TRACE [repeats]   # TRACE: a full-detail trace of a robot run

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "fdit/viz/arm3d/camera.h"
#include "fdit/viz/arm3d/query_figure.h"
#include "fdit/viz/arm3d/query_view.h"
#include "fdit/viz/common/png_writer.h"
#include "fdit/viz/inspector/offscreen_inspector.h"
#include "fdit/viz/osmesa/offscreen_view.h"
#include "fdit/viz/replay/query_pick.h"
#include "fdit/viz/replay/trace_frames.h"
#include "median_range.h"

namespace {

using fdit::bench_programs::loadAverage;
using fdit::bench_programs::MedianRange;
using fdit::bench_programs::medianRange;

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fdit::viz;
  if (argc < 2) {
    std::fprintf(stderr, "usage: fdit_bench_query3d TRACE [repeats]\n");
    return 2;
  }
  const int repeats = argc > 2 ? std::max(3, std::atoi(argv[2])) : 15;
  TraceFrames frames(argv[1]);
  const auto q = pickQuery(frames.trace(), PickRule::kMostSteps);
  if (!q) {
    std::fprintf(stderr, "no refined query in %s\n", argv[1]);
    return 1;
  }
  const fdit::trace::QueryEvent query = frames.query(*q);
  SliceFrame frame = frames.frame(Moment::atQuery(*q, query.chosen_step));

  // The stages of a query frame, timed one by one (ms): view (forward kinematics of the
  // charges, samples and search-area configurations, the arm's solids), layout (caption,
  // legend, bars, camera), raster (OSMesa/llvmpipe at supersample 2, read back and averaged),
  // compose (Cairo annotations with the picture pasted in), png (encoded in memory).
  enum Stage { kView, kLayout, kRaster, kCompose, kPng, kStages };
  const char* const stage_names[kStages] = {"view", "layout", "raster", "compose", "png"};
  std::vector<double> stage_ms[kStages];
  OffscreenView offscreen;
  auto queryFrame = [&](OffscreenView& view3d) {
    const auto t0 = Clock::now();
    auto t = t0;
    auto lap = [&](Stage s) {
      const auto now = Clock::now();
      stage_ms[s].push_back(std::chrono::duration<double, std::milli>(now - t).count());
      t = now;
    };
    QueryViewOptions options;
    options.decades = queryDecades(frame);
    const QueryView view = buildQueryView(frames.scene(), frame, options);
    lap(kView);
    const QueryFigure figure(frame, view, {1024, 768});
    const Rect& block = figure.picture();
    const Camera camera = cameraFromSpec("oblique", queryFraming(view), block.width / block.height);
    ViewSize size{static_cast<int>(block.width), static_cast<int>(block.height), 2};
    lap(kLayout);
    const RgbImage picture = view3d.render(view.figure.drawing, camera, size);
    lap(kRaster);
    const RgbImage page = composeQueryFigure(figure, picture);
    if (page.width != 1024) std::abort();
    lap(kCompose);
    std::ostringstream png;
    writePngRgb(png, page.width, page.height, 96, [&page](int y) { return page.row(y); });
    lap(kPng);
    return ms(t0);
  };
  // A frame in a view made for it, as each `fdit render3d` process draws: with the OSMesa
  // context's creation and the shaders' compilation (not part of the stages above).
  std::vector<double> cold;
  auto coldFrame = [&]() {
    const auto t0 = Clock::now();
    OffscreenView fresh;
    const std::size_t before = stage_ms[kView].size();
    queryFrame(fresh);
    for (auto& s : stage_ms) s.resize(before);
    cold.push_back(ms(t0));
  };

  InspectorSession session(argv[1]);
  InspectorState state;
  state.moment = Moment::atQuery(*q, query.chosen_step);
  OffscreenInspector inspector(1600, 1000);
  const InspectorScreenshot first = inspector.capture(session, state, 2);  // set-up: not timed
  const Rect view3d = first.layout.view3d;
  // Over the 3D picture: the caption, legend and bars are under it.
  const float y = static_cast<float>(view3d.y + 0.3 * view3d.height);
  float x = static_cast<float>(view3d.x + 0.3 * view3d.width);
  struct Count {
    std::size_t frames = 0, rasterised = 0;
  } turning, still;
  std::vector<double> a, b, c;
  // Frames 1.. of a capture (frame 0 may replay the moment), sorted by whether they rasterised.
  auto sortFrames = [&](const InspectorScreenshot& shot, Count& count) {
    for (std::size_t i = 1; i < shot.frames_ms.size(); ++i) {
      ++count.frames;
      count.rasterised += shot.redrew_3d[i] ? 1 : 0;
      (shot.redrew_3d[i] ? b : c).push_back(shot.frames_ms[i]);
    }
  };
  auto turningFrames = [&]() {
    // The pointer goes down, then drags on over the 3D picture each frame.
    const auto shot = inspector.capture(session, state, 6, [&](ImGuiIO& io, int) {
      x += 9;
      if (x > view3d.x + 0.7 * view3d.width) x = static_cast<float>(view3d.x + 0.3 * view3d.width);
      io.MousePos = ImVec2(x, y);
      io.MouseDown[0] = true;
    });
    sortFrames(shot, turning);
  };
  auto stillFrames = [&]() { sortFrames(inspector.capture(session, state, 4), still); };

  const double load_before = loadAverage();
  for (int i = 0; i < repeats; ++i) {
    a.push_back(queryFrame(offscreen));
    turningFrames();
    stillFrames();
  }
  if (b.empty() || c.empty()) {
    std::fprintf(stderr, "the drag never made the 3D view rasterise (or always did)\n");
    return 1;
  }
  // After the rest: a new context, once gone, leaves none current for the inspector's.
  for (int i = 0; i < repeats; ++i) coldFrame();
  const double load_after = loadAverage();
  const MedianRange sa = medianRange(a), sb = medianRange(b), sc = medianRange(c);
  std::printf("query %llu of %s (%zu steps), %d repeats, interleaved; load %.2f -> %.2f\n",
              static_cast<unsigned long long>(*q), argv[1], query.steps.size(), repeats,
              load_before, load_after);
  std::printf(
      "render3d query frame 1024x768 ss2, with PNG encoding: median %.1f ms (%.1f..%.1f), "
      "budget 200 ms: %s\n",
      sa.median, sa.lo, sa.hi, sa.hi <= 200 ? "met (every frame)" : "NOT met by every frame");
  std::printf("  stages, median (min..max) ms:");
  for (int s = 0; s < kStages; ++s) {
    const MedianRange st = medianRange(stage_ms[s]);
    std::printf(" %s %.1f (%.1f..%.1f)", stage_names[s], st.median, st.lo, st.hi);
  }
  const MedianRange sk = medianRange(cold);
  std::printf(
      "\n  in a new OSMesa context (as each render3d process): median %.1f ms (%.1f..%.1f)\n",
      sk.median, sk.lo, sk.hi);
  const Rect picture =
      QueryFigure(frame, buildQueryView(frames.scene(), frame, {}), {view3d.width, view3d.height})
          .picture();
  std::printf(
      "inspector 1600x1000, frames that rasterised the 3D picture (%.0fx%.0f px, supersample "
      "1): median %.1f ms (%.1f..%.1f), budget 50 ms: %s\n",
      picture.width, picture.height, sb.median, sb.lo, sb.hi, sb.median <= 50 ? "met" : "NOT met");
  std::printf(
      "  %zu of the %zu dragging frames rasterised; %zu of the %zu frames without input did\n",
      turning.rasterised, turning.frames, still.rasterised, still.frames);
  std::printf(
      "inspector 1600x1000, frames that showed the 3D picture again: median %.1f ms "
      "(%.1f..%.1f)\n",
      sc.median, sc.lo, sc.hi);
  std::printf("ratios: rasterising / reusing inspector frame %.2f (%.2f..%.2f)\n",
              sb.median / sc.median, sb.lo / sc.hi, sb.hi / sc.lo);
  return 0;
}
