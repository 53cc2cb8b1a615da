// A query step in 3D, timed: `fdit render3d --pick most-steps` at 1024x768 with supersample 2
// (build the view, rasterise, compose caption, legend and bars; no PNG write), and the
// inspector at 1600x1000 with its 3D view on, re-rendering the 3D picture every frame (the
// pointer drags the camera round) and showing it again unchanged. Budgets (issue 19): 200 ms a
// query frame, 50 ms an inspector frame. The two kinds of frame alternate (ABAB...), each
// measured `repeats` times; medians and the spread (min..max) are printed.
//
//   fdit_bench_query3d TRACE [repeats]   # TRACE: a full-detail trace of a robot run

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "fdit/viz/arm3d/camera.h"
#include "fdit/viz/arm3d/query_figure.h"
#include "fdit/viz/arm3d/query_view.h"
#include "fdit/viz/inspector/offscreen_inspector.h"
#include "fdit/viz/osmesa/offscreen_view.h"
#include "fdit/viz/replay/query_pick.h"
#include "fdit/viz/replay/trace_frames.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Spread {
  double median = 0, lo = 0, hi = 0;
};
Spread spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.front(), v.back()};
}

double loadAverage() {
  std::ifstream in("/proc/loadavg");
  double load = -1;
  in >> load;
  return load;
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

  OffscreenView offscreen;
  auto queryFrame = [&]() {
    const auto t0 = Clock::now();
    QueryViewOptions options;
    options.decades = queryDecades(frame);
    const QueryView view = buildQueryView(frames.scene(), frame, options);
    const QueryFigure figure(frame, view, {1024, 768});
    const Rect& block = figure.picture();
    const Camera camera = cameraFromSpec("oblique", queryFraming(view), block.width / block.height);
    ViewSize size{static_cast<int>(block.width), static_cast<int>(block.height), 2};
    const RgbImage picture = offscreen.render(view.figure.drawing, camera, size);
    const RgbImage page = composeQueryFigure(figure, picture);
    if (page.width != 1024) std::abort();
    return ms(t0);
  };

  InspectorSession session(argv[1]);
  InspectorState state;
  state.moment = Moment::atQuery(*q, query.chosen_step);
  OffscreenInspector inspector(1600, 1000);
  inspector.capture(session, state, 2);  // set-up and the first frame: not timed
  float x = 750;
  int turned = 0;
  auto turningFrames = [&]() {
    // Every frame the pointer drags on over the 3D picture: the camera turns and the picture
    // is drawn anew (counted: a frame whose azimuth did not change would flatter the time).
    const double before = state.orbit_azimuth;
    const auto shot = inspector.capture(session, state, 4, [&x](ImGuiIO& io, int) {
      x += 9;
      if (x > 1000) x = 750;
      io.MousePos = ImVec2(x, 200);
      io.MouseDown[0] = true;
    });
    if (state.orbit_azimuth != before) ++turned;
    return shot.frame_ms;
  };
  auto stillFrames = [&]() { return inspector.capture(session, state, 4).frame_ms; };

  std::vector<double> a, b, c;
  const double load_before = loadAverage();
  for (int i = 0; i < repeats; ++i) {
    a.push_back(queryFrame());
    b.push_back(turningFrames());
    c.push_back(stillFrames());
  }
  const double load_after = loadAverage();
  const Spread sa = spread(a), sb = spread(b), sc = spread(c);
  std::printf("query %llu of %s (%zu steps), %d repeats, interleaved; load %.2f -> %.2f\n",
              static_cast<unsigned long long>(*q), argv[1], query.steps.size(), repeats,
              load_before, load_after);
  std::printf("render3d query frame 1024x768 ss2: median %.1f ms (%.1f..%.1f), budget 200 ms: %s\n",
              sa.median, sa.lo, sa.hi, sa.median <= 200 ? "met" : "NOT met");
  std::printf(
      "inspector 1600x1000, 3D re-drawn every frame: median %.1f ms (%.1f..%.1f), "
      "budget 50 ms: %s\n",
      sb.median, sb.lo, sb.hi, sb.median <= 50 ? "met" : "NOT met");
  std::printf("(the camera turned in %d of %d re-drawn captures; 3D view at x %.0f..%.0f)\n",
              turned, repeats, inspector.capture(session, state, 2).layout.view3d.x,
              inspector.capture(session, state, 2).layout.view3d.right());
  std::printf("inspector 1600x1000, 3D unchanged: median %.1f ms (%.1f..%.1f)\n", sc.median, sc.lo,
              sc.hi);
  std::printf("ratios: re-drawn / unchanged inspector frame %.2f (%.2f..%.2f)\n",
              sb.median / sc.median, sb.lo / sc.hi, sb.hi / sc.lo);
  return 0;
}
