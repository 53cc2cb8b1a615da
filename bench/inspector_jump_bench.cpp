// The inspector's frame after a jump, timed in-process as a user meets it: one session open
// on a trace, the shown moment moved to another query (as End, Home or a click on the query
// slider moves it) and the next frame drawn offscreen at 1600x1000. Each jump lands on one of
// five queries spread over the run (the 10th, a quarter, half, three quarters, the last),
// visited in a rotating order so that every target is reached from every other; the frame
// after the jump (replay from the nearest kept state, the figure laid out again, the sample
// dots rasterised) and the still frame after it are timed apart. Then, in a second session
// left idle until its replay is warmed ahead (as a viewer does between frames), the first
// visit to each target, in several such sessions. Budget (issue 21): 40 ms a frame after a
// jump at any query. Medians and the spread (min..max) over the rounds.
//
//   fdit_bench_inspector_jump TRACE [rounds]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fdit/viz/inspector/offscreen_inspector.h"
#include "median_range.h"

namespace {

using fdit::bench_programs::loadAverage;
using fdit::bench_programs::MedianRange;
using fdit::bench_programs::medianRange;

}  // namespace

int main(int argc, char** argv) {
  using namespace fdit::viz;
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "usage: fdit_bench_inspector_jump TRACE [rounds (default 9)]\n");
    return argc < 2 ? 2 : 0;
  }
  const int rounds = argc > 2 ? std::max(3, std::atoi(argv[2])) : 9;
  InspectorSession session(argv[1]);
  const std::size_t queries = session.frames().index().queryEntries().size();
  if (queries < 20) {
    std::fprintf(stderr, "%s has %zu queries: too few to jump about in\n", argv[1], queries);
    return 1;
  }
  const std::vector<std::uint64_t> targets{10, queries / 4, queries / 2, 3 * queries / 4,
                                           queries - 1};
  std::vector<std::size_t> chosen;
  for (std::uint64_t q : targets) chosen.push_back(session.frames().query(q).chosen_step);

  OffscreenInspector inspector(1600, 1000);
  InspectorState state;
  state.moment = Moment::atQuery(targets[0], chosen[0]);
  const double opened_ms = inspector.capture(session, state, 2).first_frame_ms;  // not a jump

  std::vector<std::vector<double>> jump(targets.size()), still(targets.size()),
      replay(targets.size());
  const double load_before = loadAverage();
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t k = 0; k < targets.size(); ++k) {
      // Round r visits the targets in steps of r + 1 (mod 5): every pair of targets follows
      // each other in some round.
      const std::size_t t =
          (k * static_cast<std::size_t>(r % 4 + 1) + static_cast<std::size_t>(r)) % targets.size();
      state.moment = Moment::atQuery(targets[t], chosen[t]);
      const InspectorScreenshot shot = inspector.capture(session, state, 2);
      jump[t].push_back(shot.frames_ms[0]);
      still[t].push_back(shot.frames_ms[1]);
      replay[t].push_back(session.lastReplayMs());
    }
  }
  // A user who opens the run and looks for a moment before jumping: idle frames replay ahead
  // (InspectorUi warms the checkpoints between frames), then each target is visited once. One
  // visit a session is all there is of a first visit, so several fresh sessions give the spread.
  const int fresh_rounds = std::max(3, rounds / 2);
  std::vector<std::vector<double>> first_visit(targets.size()), first_replay(targets.size());
  int idle_frames = 0;
  double idle_ms = 0;
  for (int r = 0; r < fresh_rounds; ++r) {
    InspectorSession fresh(argv[1]);
    InspectorState at10;
    at10.moment = Moment::atQuery(targets[0], chosen[0]);
    idle_frames = 0;
    idle_ms = 0;
    while (!fresh.frames().warmed() && idle_frames < 2000) {
      const InspectorScreenshot shot = inspector.capture(fresh, at10, 2);
      idle_frames += 2;
      for (double f : shot.frames_ms) idle_ms += f;
    }
    // The last query first in every other round, as Ctrl+End would reach it.
    const std::vector<std::size_t> order =
        r % 2 == 0 ? std::vector<std::size_t>{4, 1, 3, 2} : std::vector<std::size_t>{2, 3, 1, 4};
    for (std::size_t t : order) {
      InspectorState s;
      s.moment = Moment::atQuery(targets[t], chosen[t]);
      first_visit[t].push_back(inspector.capture(fresh, s, 2).frames_ms[0]);
      first_replay[t].push_back(fresh.lastReplayMs());
    }
  }
  const double load_after = loadAverage();
  std::printf("%s: %zu queries; %d rounds, 1600x1000; load %.2f -> %.2f; opening frame %.1f ms\n",
              argv[1], queries, rounds, load_before, load_after, opened_ms);
  std::printf("%-10s %-28s %-24s %-22s\n", "query", "frame after a jump, ms", "of it replay, ms",
              "still frame, ms");
  double worst = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const MedianRange j = medianRange(jump[t]), p = medianRange(replay[t]),
                      s = medianRange(still[t]);
    worst = std::max(worst, j.median);
    std::printf("%-10llu %6.1f (%6.1f..%6.1f)       %6.1f (%6.1f..%6.1f)   %6.1f (%6.1f..%6.1f)\n",
                static_cast<unsigned long long>(targets[t]), j.median, j.lo, j.hi, p.median, p.lo,
                p.hi, s.median, s.lo, s.hi);
  }
  std::printf(
      "first visits in %d fresh sessions, each after %d idle frames (%.0f ms in all) warmed the "
      "replay:\n",
      fresh_rounds, idle_frames, idle_ms);
  for (std::size_t t = 1; t < targets.size(); ++t) {
    const MedianRange v = medianRange(first_visit[t]), p = medianRange(first_replay[t]);
    worst = std::max(worst, v.median);
    std::printf("%-10llu %6.1f (%6.1f..%6.1f)       %6.1f (%6.1f..%6.1f)\n",
                static_cast<unsigned long long>(targets[t]), v.median, v.lo, v.hi, p.median, p.lo,
                p.hi);
  }
  const MedianRange first = medianRange(jump.front()), last = medianRange(jump.back());
  std::printf("last / 10th query, frame after a jump: %.2f (%.2f..%.2f)\n",
              last.median / first.median, last.lo / first.hi, last.hi / first.lo);
  std::printf("budget 40 ms a frame after a jump at any query: %s (worst median: %.1f ms)\n",
              worst <= 40 ? "met" : "NOT met", worst);
  return 0;
}
