// The sample dots a figure hands its canvas, one layer off the slab (faded) and one on it:
// planned with the figure, in sample order, without the shown step's charges (drawn on their
// own), the same on every draw (a live view draws one figure every frame).

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "fdit/viz/slice/figure_drawing.h"
#include "fdit/viz/slice/slice_figure.h"
#include "support/known_frames.h"

namespace fdit::viz {
namespace {

// Keeps the dot layers drawn, by group; draws nothing.
class DotRecorder : public Canvas {
 public:
  std::vector<std::pair<std::string, std::vector<Dot>>> layers;

  void dots(const std::vector<Dot>& d, double) override { layers.push_back({group_, d}); }
  void line(Vec2, Vec2, const Stroke&) override {}
  void polyline(const std::vector<Vec2>&, const Stroke&) override {}
  void segments(const std::vector<Vec2>&, const Stroke&) override {}
  void polygon(const std::vector<Vec2>&, const Style&) override {}
  void rect(const Rect&, const Style&) override {}
  void circle(Vec2, double, const Style&) override {}
  void ellipse(Vec2, double, double, double, const Style&) override {}
  void arrow(Vec2, Vec2, const ArrowStyle&) override {}
  void text(Vec2, std::string_view, const TextStyle&) override {}
  void pushClip(const Rect&) override {}
  void popClip() override {}
  void beginGroup(std::string_view name) override { group_ = std::string(name); }
  void endGroup() override { group_.clear(); }

 private:
  std::string group_;
};

bool same(const std::vector<Dot>& a, const std::vector<Dot>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].centre.x != b[i].centre.x || a[i].centre.y != b[i].centre.y ||
        a[i].fill.r != b[i].fill.r || a[i].fill.g != b[i].fill.g || a[i].fill.b != b[i].fill.b ||
        a[i].fill.a != b[i].fill.a) {
      return false;
    }
  }
  return true;
}

const std::vector<Dot>& layer(const DotRecorder& r, const std::string& group) {
  for (const auto& [name, dots] : r.layers) {
    if (name == group) return dots;
  }
  static const std::vector<Dot> none;
  return none;
}

TEST(SliceDots, OffTheSlabFadedOnItWholeInSampleOrderTheSameOnEveryDraw) {
  const SliceFrame frame = test::knownSlab();
  FigureOptions options = test::knownSlabOptions();
  const SliceFigure figure(frame, options);
  DotRecorder first, second;
  figure.draw(first);
  figure.draw(second);
  const std::vector<Dot>& faded = layer(first, "samples.faded");
  const std::vector<Dot>& on = layer(first, "samples");
  ASSERT_EQ(faded.size(), 2u);
  ASSERT_EQ(on.size(), 1u);
  const Vec2 s4 = figure.toPixel({0.7, 0.7, 0.9}), s5 = figure.toPixel({0.7, 0.3, 0.1});
  EXPECT_EQ(faded[0].centre.x, s4.x);
  EXPECT_EQ(faded[0].centre.y, s4.y);
  EXPECT_EQ(faded[1].centre.x, s5.x);
  EXPECT_EQ(faded[1].centre.y, s5.y);
  EXPECT_EQ(faded[1].fill.r, sampleDotColour(false, true).r);
  EXPECT_EQ(on[0].centre.x, figure.toPixel({0.3, 0.3, 0.52}).x);
  EXPECT_EQ(on[0].fill.b, sampleDotColour(true, false).b);
  ASSERT_EQ(second.layers.size(), first.layers.size());
  for (std::size_t i = 0; i < first.layers.size(); ++i) {
    EXPECT_EQ(second.layers[i].first, first.layers[i].first);
    EXPECT_TRUE(same(second.layers[i].second, first.layers[i].second)) << first.layers[i].first;
  }

  options.off_slab = OffSlab::kHide;
  DotRecorder hidden;
  SliceFigure(frame, options).draw(hidden);
  EXPECT_TRUE(layer(hidden, "samples.faded").empty());
  EXPECT_EQ(layer(hidden, "samples").size(), 1u);
}

TEST(SliceDots, TheShownStepsChargesAndSwitchedOffKindsAreLeftOut) {
  const SliceFrame frame = test::knownCorridor();
  std::set<trace::SampleId> charges;
  for (const trace::Charge& c : frame.currentStep()->charges) charges.insert(c.id);
  std::size_t valid = 0, invalid = 0;
  for (const FrameSample& s : frame.samples) {
    if (charges.count(s.id) == 0) (s.valid ? valid : invalid) += 1;
  }
  ASSERT_GT(invalid, 0u);
  FigureOptions options;
  DotRecorder all;
  SliceFigure(frame, options).draw(all);
  EXPECT_EQ(layer(all, "samples").size(), valid + invalid);

  options.layers.valid_samples = false;
  DotRecorder only_invalid;
  SliceFigure(frame, options).draw(only_invalid);
  const std::vector<Dot>& dots = layer(only_invalid, "samples");
  EXPECT_EQ(dots.size(), invalid);
  for (const Dot& d : dots) EXPECT_EQ(d.fill.r, sampleDotColour(false, false).r);
}

}  // namespace
}  // namespace fdit::viz
