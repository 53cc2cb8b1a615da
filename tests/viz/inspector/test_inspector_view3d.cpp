// The inspector's 3D view on a robot trace (a DARKO run): beside the slice, it shows the
// selected query step with its charges, force arrow and search area, and a drag over it turns
// the camera (the picture changes), all offscreen as `fdit inspect --screenshot` draws it.

#include <gtest/gtest.h>
#include <imgui.h>
#include <unistd.h>

#include <filesystem>

#include "fdit/viz/inspector/offscreen_inspector.h"
#include "fdit/viz/replay/query_pick.h"
#include "support/run_command.h"

namespace fdit::viz {
namespace {

namespace fs = std::filesystem;

bool isGreen(const Rgba& c) {
  return c.g > 0.35 && c.g > c.r + 0.25 && c.g > c.b + 0.2;
}
bool isRed(const Rgba& c) {
  return c.r > 0.45 && c.g < 0.25 && c.b < 0.25;
}
bool isBlue(const Rgba& c) {
  return c.b > 0.45 && c.r < 0.3 && c.b > c.g + 0.25;
}
bool isOrange(const Rgba& c) {
  return c.r > c.b + 0.08 && c.g > c.b && c.r >= c.g;
}

TEST(InspectorView3d, ShowsTheQueryStepBesideTheSliceAndTurnsWithTheMouse) {
  const fs::path dir = fs::temp_directory_path() / ("fdit-view3d-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string trace = (dir / "darko.fdtrace.zst").string();
  const auto r = runCommand(fditCommand(std::string("plan --scene ") + FDIT_SOURCE_DIR +
                                        "/scenes/darko-shelf.yaml --planner fdit --seed 4 "
                                        "--batches 2 --trace " +
                                        trace));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  InspectorSession session(trace);
  InspectorState state;
  const auto q = pickQuery(session.frames().trace(), PickRule::kMostSteps);
  ASSERT_TRUE(q.has_value());
  state.moment = Moment::atQuery(*q, 0);
  OffscreenInspector inspector(1400, 900);
  const InspectorScreenshot shot = inspector.capture(session, state);
  const Rect& v = shot.layout.view3d;
  ASSERT_GT(v.width, 300);
  EXPECT_LE(shot.layout.view.right(), v.x) << "the slice keeps the left part";
  int green = 0, red = 0, blue = 0, orange = 0;
  std::vector<Rgba> before;
  for (int y = static_cast<int>(v.y); y < static_cast<int>(v.y + 0.6 * v.height); ++y) {
    for (int x = static_cast<int>(v.x); x < static_cast<int>(v.right()); ++x) {
      const Rgba c = shot.image.at(x, y);
      before.push_back(c);
      green += isGreen(c);
      red += isRed(c);
      blue += isBlue(c);
      orange += isOrange(c);
    }
  }
  EXPECT_GT(green, 10);
  EXPECT_GT(red, 20);
  EXPECT_GT(blue, 20);
  EXPECT_GT(orange, 500);

  // Drag across the picture: the camera turns, the state says so, the picture changes.
  const float cx = static_cast<float>(v.x + v.width / 2), cy = static_cast<float>(v.y + 100);
  const InspectorScreenshot turned =
      inspector.capture(session, state, 6, [cx, cy](ImGuiIO& io, int frame) {
        io.MousePos = ImVec2(cx + 25.0f * static_cast<float>(frame), cy);
        io.MouseDown[0] = frame >= 1 && frame <= 4;
      });
  EXPECT_NE(state.orbit_azimuth, InspectorState::kOrbitAzimuth);
  int changed = 0;
  std::size_t i = 0;
  for (int y = static_cast<int>(v.y); y < static_cast<int>(v.y + 0.6 * v.height); ++y) {
    for (int x = static_cast<int>(v.x); x < static_cast<int>(v.right()); ++x) {
      const Rgba a = before[i++], b = turned.image.at(x, y);
      changed += std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) > 0.1;
    }
  }
  EXPECT_GT(changed, 2000);
  // The picture is rasterised only when its camera changed: a drag's turn is drawn the frame
  // after the pointer moved (frame 2 is the first drag, 3 the first new picture), and frames
  // without input show the last picture again (what fdit_bench_query3d tells frames apart by).
  EXPECT_EQ(turned.redrew_3d, (std::vector<bool>{false, false, false, true, true, true}));
  EXPECT_TRUE(shot.redrew_3d.front());  // the view's first picture
  const InspectorScreenshot still = inspector.capture(session, state, 4);
  EXPECT_EQ(still.redrew_3d, std::vector<bool>(4, false));
  EXPECT_EQ(still.frames_ms.size(), 4u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fdit::viz
