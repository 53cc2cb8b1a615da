// The inspector's UI driven as a user drives it, offscreen: a key press moves the state the
// way pressKey says, and the wheel over the plot zooms its window about the pointer.

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <regex>
#include <string>

#include "fdit/viz/inspector/offscreen_inspector.h"
#include "fdit/viz/render/render_request.h"
#include "support/known_trace.h"

namespace fdit::viz {
namespace {

class InspectorInput : public ::testing::Test {
 protected:
  void SetUp() override {
    test::writeKnownTrace(trace_);
    session_ = std::make_unique<InspectorSession>(trace_);
    session_->navigator().toQuery(state_, test::kKnownQuery);
  }
  std::string trace_ = test::outputPath("inspector-input.jsonl");
  OffscreenInspector inspector_{1200, 800};
  std::unique_ptr<InspectorSession> session_;
  InspectorState state_;
};

TEST_F(InspectorInput, EachArrowKeyPressIsOneMove) {
  // Queries 5 (one step) and 6 (two): 5/0 -> 6/0 -> 5/0 -> 6/1 (chosen) -> 5/0.
  for (const auto& [key, move] : {std::pair{ImGuiKey_RightArrow, InspectorKey::kRight},
                                  std::pair{ImGuiKey_LeftArrow, InspectorKey::kLeft},
                                  std::pair{ImGuiKey_DownArrow, InspectorKey::kDown},
                                  std::pair{ImGuiKey_Home, InspectorKey::kHome}}) {
    InspectorState expected = state_;
    ASSERT_TRUE(pressKey(session_->navigator(), expected, move));
    // Down in the first frame, up in the others: one press.
    inspector_.capture(*session_, state_, 3,
                       [key = key](ImGuiIO& io, int frame) { io.KeysDown[key] = frame == 0; });
    EXPECT_EQ(state_.moment.describe(), expected.moment.describe());
  }
}

TEST_F(InspectorInput, TheWheelOverThePlotZoomsAboutThePointer) {
  const InspectorScreenshot before = inspector_.capture(*session_, state_);
  const PageSize page{before.layout.view.width, before.layout.view.height};
  const SliceFigure& figure = session_->figure(state_, page);
  const PlaneBox window = figure.transform().window();
  const Vec2 pointer = figure.toPixel({0.5, 0.5});  // the corridor's middle
  const Vec2 screen{before.layout.view.x + pointer.x, before.layout.view.y + pointer.y};
  inspector_.capture(*session_, state_, 2, [&](ImGuiIO& io, int frame) {
    io.MousePos = ImVec2(static_cast<float>(screen.x), static_cast<float>(screen.y));
    io.MouseWheel = frame == 0 ? 1 : 0;
  });
  ASSERT_TRUE(state_.window);
  const PlaneBox& w = *state_.window;
  EXPECT_NEAR(w.upper.x - w.lower.x, 0.85 * (window.upper.x - window.lower.x), 1e-3);
  EXPECT_NEAR(w.upper.y - w.lower.y, 0.85 * (window.upper.y - window.lower.y), 1e-3);
  // The point under the pointer stays where it was: 0.5 keeps its share of the window.
  EXPECT_NEAR((0.5 - w.lower.x) / (w.upper.x - w.lower.x),
              (0.5 - window.lower.x) / (window.upper.x - window.lower.x), 1e-3);
  // And the request for `fdit render` carries the window along.
  const RenderRequest r = session_->renderRequest(state_, page, "x.png");
  ASSERT_TRUE(r.figure.window);
  EXPECT_DOUBLE_EQ(r.figure.window->lower.x, w.lower.x);
}

TEST_F(InspectorInput, TheCopiedCommandHasAWholePixelSize) {
  // 0.28 of 1280 is 358.4: once a view of 921.6 px and `--size 921.5999999999999x682`.
  for (const auto& [width, height] : {std::pair{1280.0, 800.0}, std::pair{1366.0, 768.0},
                                      std::pair{1111.0, 777.0}, std::pair{1280.5, 720.25}}) {
    for (const bool with_3d : {false, true}) {
      const InspectorLayout l = inspectorLayout(width, height, with_3d);
      for (const Rect& r : {l.view, l.timeline, l.side, l.view3d}) {
        for (const double v : {r.x, r.y, r.width, r.height}) {
          EXPECT_EQ(v, std::round(v)) << width << "x" << height << (with_3d ? " with 3D" : "");
        }
      }
      const RenderRequest request =
          session_->renderRequest(state_, {l.view.width, l.view.height}, "figure.png");
      std::string line;
      for (const std::string& word : renderArguments(request)) line += " " + word;
      EXPECT_TRUE(std::regex_search(line, std::regex(" --size [0-9]+x[0-9]+ "))) << line;
    }
  }
}

}  // namespace
}  // namespace fdit::viz
