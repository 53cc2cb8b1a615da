// ImGuiCanvas, the slice figure's backend on an ImGui draw list, drawn offscreen (OSMesa and
// the inspector's GL 3 renderer): each Canvas call puts its colour where the call says and
// nowhere else, including what ImGui has no primitive for (dashes, rotated ellipses, concave
// arrows, aligned and rotated text, clips), and a layer of many dots is one picture that the
// next frame reuses.

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <stdexcept>

#include "fdit/viz/inspector/dot_layers.h"
#include "fdit/viz/inspector/gl3_renderer.h"
#include "fdit/viz/inspector/imgui_canvas.h"
#include "fdit/viz/inspector/inspector_context.h"
#include "fdit/viz/osmesa/osmesa_surface.h"
#include "support/png_pixels.h"

namespace fdit::viz {
namespace {

const Rgba kWhite{1, 1, 1}, kRed{0.9, 0.1, 0.1}, kBlue{0.1, 0.2, 0.9}, kInk{0, 0, 0};

// Draws onto a white 300 x 200 picture through ImGuiCanvas, as the inspector's view does.
class ImGuiCanvasTest : public ::testing::Test {
 protected:
  RgbImage draw(const DrawFunction& f, DotLayers* dot_layers = nullptr) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(300, 200);
    io.DeltaTime = 1.0f / 60;
    ImGui::NewFrame();
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    list->AddRectFilled(ImVec2(0, 0), ImVec2(300, 200), IM_COL32_WHITE);
    ImGuiCanvas canvas(list, context_.fonts(), {0, 0}, dot_layers);
    f(canvas);
    ImGui::Render();
    renderer_.render(*ImGui::GetDrawData(), 300, 200);
    return surface_.read();
  }
  static bool is(const RgbImage& image, double x, double y, const Rgba& c) {
    return test::near(image.at(static_cast<int>(x), static_cast<int>(y)), c, 4.0 / 255);
  }
  static bool inked(const RgbImage& image, int x, int y) {
    const Rgba c = image.at(x, y);
    return c.r + c.g + c.b < 2.4;
  }

  OsmesaSurface surface_{300, 200, 0};
  InspectorContext context_;
  Gl3Renderer renderer_;
};

TEST_F(ImGuiCanvasTest, FillsAndOutlinesSitWhereCairoPutsThem) {
  const RgbImage image = draw([](Canvas& c) {
    c.rect({20, 20, 60, 40}, Style::filled(kRed));
    c.rect({120, 20, 60, 40}, Style::outlined({kBlue, 4}));
    c.circle({250, 50}, 20, Style::filledOutlined(kWhite, {kInk, 3}));
  });
  EXPECT_TRUE(is(image, 50, 40, kRed));
  EXPECT_TRUE(is(image, 19, 40, kWhite));
  EXPECT_TRUE(is(image, 81, 40, kWhite));
  // A 4 px outline is centred on the rectangle's edge: 2 px either side of x = 120.
  EXPECT_TRUE(is(image, 118.5, 40, kBlue));
  EXPECT_TRUE(is(image, 121.5, 40, kBlue));
  EXPECT_TRUE(is(image, 150, 40, kWhite));
  EXPECT_TRUE(is(image, 250, 50, kWhite));  // the circle's white fill
  EXPECT_TRUE(is(image, 250, 30, kInk));    // its ring at radius 20
  EXPECT_TRUE(is(image, 250, 74, kWhite));
}

TEST_F(ImGuiCanvasTest, ADashedLineHasGapsAndASolidOneNone) {
  const RgbImage image = draw([](Canvas& c) {
    c.line({20, 50}, {280, 50}, {kInk, 3, 10});
    c.polyline({{20, 120}, {280, 120}}, {kInk, 3});
  });
  auto runs = [&](int y) {
    int changes = 0;
    for (int x = 21; x < 279; ++x) changes += inked(image, x, y) != inked(image, x + 1, y);
    return changes;
  };
  EXPECT_GE(runs(50), 20);  // 13 dashes, 12 gaps in 260 px
  EXPECT_EQ(runs(120), 0);
  EXPECT_TRUE(inked(image, 25, 50));   // the first dash starts at the line's start
  EXPECT_FALSE(inked(image, 35, 50));  // and the first gap follows it
}

TEST_F(ImGuiCanvasTest, AnEllipseTurnsClockwiseOnThePageByItsAngle) {
  const RgbImage image = draw([](Canvas& c) {
    c.ellipse({80, 100}, 50, 12, M_PI / 2, Style::filled(kBlue));  // long axis now vertical
    c.ellipse({220, 100}, 50, 12, M_PI / 4, Style::filled(kRed));  // down to the right
  });
  EXPECT_TRUE(is(image, 80, 140, kBlue));
  EXPECT_TRUE(is(image, 80, 60, kBlue));
  EXPECT_TRUE(is(image, 120, 100, kWhite));
  EXPECT_TRUE(is(image, 220 + 28, 100 + 28, kRed));
  EXPECT_TRUE(is(image, 220 - 28, 100 - 28, kRed));
  EXPECT_TRUE(is(image, 220 + 28, 100 - 28, kWhite));
}

TEST_F(ImGuiCanvasTest, AnArrowIsFilledOnItsShaftAndHeadButNotBesideTheShaft) {
  const RgbImage image = draw([](Canvas& c) { c.arrow({30, 100}, {270, 100}, {kRed, 8, 40, 40}); });
  EXPECT_TRUE(is(image, 100, 100, kRed));    // shaft
  EXPECT_TRUE(is(image, 250, 100, kRed));    // head
  EXPECT_TRUE(is(image, 240, 112, kRed));    // a barb
  EXPECT_TRUE(is(image, 100, 112, kWhite));  // beside the shaft
  EXPECT_TRUE(is(image, 275, 100, kWhite));  // past the tip
}

TEST_F(ImGuiCanvasTest, TextIsPlacedByItsAlignmentAndTurnedByItsRotation) {
  TextStyle right{20, kInk, HAlign::kRight, VAlign::kBaseline};
  TextStyle turned{20, kInk, HAlign::kCentre, VAlign::kMiddle};
  turned.rotation = -M_PI / 2;
  const RgbImage image = draw([&](Canvas& c) {
    c.text({150, 60}, "Wall x0", right);
    c.text({250, 120}, "upwards", turned);
  });
  // Right-aligned on its baseline: all ink left of x = 150, above y = 60 but for descenders.
  int left = 0, right_of = 0, x_min = 300;
  for (int y = 30; y < 70; ++y) {
    for (int x = 60; x < 200; ++x) {
      if (!inked(image, x, y)) continue;
      (x < 151 ? left : right_of) += 1;
      x_min = std::min(x_min, x);
    }
  }
  EXPECT_GT(left, 50);
  EXPECT_EQ(right_of, 0);
  EXPECT_LT(x_min, 100) << "\"Wall x0\" at 20 px is some 70 px wide";
  // Turned a quarter: taller than wide, centred on the anchor.
  int x0 = 300, x1 = 0, y0 = 200, y1 = 0;
  for (int y = 40; y < 200; ++y) {
    for (int x = 200; x < 300; ++x) {
      if (!inked(image, x, y)) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  EXPECT_GT(y1 - y0, 2 * (x1 - x0));
  EXPECT_NEAR((y0 + y1) / 2.0, 120, 4);
  EXPECT_NEAR((x0 + x1) / 2.0, 250, 5);
}

TEST_F(ImGuiCanvasTest, AClipKeepsDrawingInsideItAndScopesMustNest) {
  const RgbImage image = draw([](Canvas& c) {
    c.pushClip({50, 50, 100, 100});
    c.beginGroup("inside");
    c.rect({0, 0, 300, 200}, Style::filled(kBlue));
    c.endGroup();
    c.popClip();
    EXPECT_THROW(c.popClip(), std::logic_error);
    c.beginGroup("open");
    EXPECT_THROW(c.popClip(), std::logic_error);
    c.endGroup();
  });
  EXPECT_TRUE(is(image, 100, 100, kBlue));
  EXPECT_TRUE(is(image, 40, 100, kWhite));
  EXPECT_TRUE(is(image, 160, 100, kWhite));
  EXPECT_TRUE(is(image, 100, 160, kWhite));
}

// A grid of 10 x 7 dots (more than a canvas draws as shapes), alternately red and blue, 20 px
// apart; then one blue dot over the first red one, half a radius off.
std::vector<Dot> gridOfDots() {
  std::vector<Dot> dots;
  for (int j = 0; j < 7; ++j) {
    for (int i = 0; i < 10; ++i)
      dots.push_back({{30.0 + 20 * i, 40.0 + 20 * j}, (i + j) % 2 ? kBlue : kRed});
  }
  dots.push_back({{33, 40}, kBlue});
  return dots;
}

TEST_F(ImGuiCanvasTest, ALayerOfDotsIsOnePictureWithTheShapesColoursAndOrder) {
  const std::vector<Dot> dots = gridOfDots();
  DotLayers layers;
  const RgbImage shapes = draw([&](Canvas& c) { c.dots(dots, 6); });
  const RgbImage picture = draw([&](Canvas& c) { c.dots(dots, 6); }, &layers);
  EXPECT_EQ(layers.rasterised(), 1u);
  for (const RgbImage* image : {&shapes, &picture}) {
    EXPECT_TRUE(is(*image, 50, 40, kBlue));   // dot (1, 0)
    EXPECT_TRUE(is(*image, 70, 40, kRed));    // dot (2, 0)
    EXPECT_TRUE(is(*image, 30, 60, kBlue));   // dot (0, 1)
    EXPECT_TRUE(is(*image, 40, 40, kWhite));  // between dots
    EXPECT_TRUE(is(*image, 30, 48, kWhite));  // 8 px below a dot of radius 6
    EXPECT_TRUE(is(*image, 35, 40, kBlue));   // the last dot covers the first
    EXPECT_TRUE(is(*image, 25, 40, kRed));    // ... where it reaches
  }
  // Pixel for pixel the picture is the shapes' anti-aliased discs, up to the edges' shading.
  int apart = 0;
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 300; ++x)
      apart += test::near(shapes.at(x, y), picture.at(x, y), 0.2) ? 0 : 1;
  }
  EXPECT_LT(apart, 100) << "of " << dots.size() << " dots";
}

TEST_F(ImGuiCanvasTest, ADotLayerIsRasterisedAgainOnlyWhenItsDotsOrClipChange) {
  std::vector<Dot> dots = gridOfDots();
  DotLayers layers;
  draw([&](Canvas& c) { c.dots(dots, 6); }, &layers);
  draw([&](Canvas& c) { c.dots(dots, 6); }, &layers);
  EXPECT_EQ(layers.rasterised(), 1u);
  dots[5].fill = kInk;
  const RgbImage changed = draw([&](Canvas& c) { c.dots(dots, 6); }, &layers);
  EXPECT_EQ(layers.rasterised(), 2u);
  EXPECT_TRUE(is(changed, 130, 40, kInk));
  const RgbImage clipped = draw(
      [&](Canvas& c) {
        c.pushClip({0, 0, 100, 200});
        c.dots(dots, 6);
        c.popClip();
      },
      &layers);
  EXPECT_EQ(layers.rasterised(), 3u);
  EXPECT_TRUE(is(clipped, 70, 40, kRed));
  EXPECT_TRUE(is(clipped, 130, 40, kWhite));  // past the clip
  draw([&](Canvas& c) { c.dots(dots, 6); }, &layers);
  EXPECT_EQ(layers.rasterised(), 3u) << "the unclipped layer is still kept";
}

}  // namespace
}  // namespace fdit::viz
