#include <cmath>

#include "fdit/viz/slice/figure_drawing.h"

namespace fdit::viz {
namespace {

const Rgba kWhite{1, 1, 1};

}  // namespace

Rgba sampleDotColour(bool valid, bool faded) {
  const Rgba colour = valid ? palette::kValidSample : palette::kInvalidSample;
  return faded ? mix(colour, kWhite, kFade) : colour;
}

void drawSampleDot(Canvas& canvas, Vec2 at, bool valid, bool faded, const FigureSizes& sizes) {
  canvas.circle(at, sizes.sample_radius, Style::filled(sampleDotColour(valid, faded)));
}

// Larger, with a dark rim: a member of the query's charge set.
void drawChargeDot(Canvas& canvas, Vec2 at, bool valid, const FigureSizes& sizes) {
  const Rgba colour = valid ? palette::kValidSample : palette::kInvalidSample;
  const Rgba rim = valid ? palette::kAttraction : palette::kRepulsion;
  canvas.circle(at, sizes.charge_radius,
                Style::filledOutlined(colour, {rim, 0.35 * sizes.sample_radius}));
}

// A diamond, so it reads as "start" even in gray print.
void drawStartMarker(Canvas& canvas, Vec2 at, const FigureSizes& sizes) {
  const double r = sizes.marker * 1.25;
  canvas.polygon({{at.x, at.y - r}, {at.x + r, at.y}, {at.x, at.y + r}, {at.x - r, at.y}},
                 Style::filledOutlined(palette::kStart, {kWhite, 0.12 * sizes.marker}));
}

// A five-pointed star.
void drawGoalMarker(Canvas& canvas, Vec2 at, const FigureSizes& sizes) {
  std::vector<Vec2> star;
  const double outer = sizes.marker * 1.35, inner = 0.45 * outer;
  for (int i = 0; i < 10; ++i) {
    const double angle = -M_PI / 2 + i * M_PI / 5;
    const double r = i % 2 == 0 ? outer : inner;
    star.push_back({at.x + r * std::cos(angle), at.y + r * std::sin(angle)});
  }
  canvas.polygon(star, Style::filledOutlined(palette::kGoal, {kWhite, 0.12 * sizes.marker}));
}

ArrowStyle chargeArrowStyle(bool attracts, const FigureSizes& sizes) {
  ArrowStyle style = sizes.charge_arrow;
  style.colour = attracts ? palette::kAttraction : palette::kRepulsion;
  return style;
}

}  // namespace fdit::viz
