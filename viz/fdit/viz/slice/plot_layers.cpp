#include <algorithm>
#include <unordered_set>

#include "fdit/common/populate_pages.h"
#include "fdit/viz/slice/figure_drawing.h"

namespace fdit::viz {
namespace {

const Rgba kWhite{1, 1, 1};

Rect pixelRect(const FigurePlan& plan, const PlaneBox& box) {
  const Vec2 a = plan.transform(box.lower), b = plan.transform(box.upper);
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::abs(b.x - a.x), std::abs(b.y - a.y)};
}

void drawEllipse(Canvas& canvas, const FigurePlan& plan, const PlaneEllipse& e, const Stroke& s) {
  const double scale = plan.transform.pixelsPerUnit();
  // The page's y points down, so a counter-clockwise angle in the plane is clockwise there.
  canvas.ellipse(plan.transform(e.centre), e.semi_major * scale, e.semi_minor * scale, -e.angle,
                 Style::outlined(s));
}

bool visible(const FigurePlan& plan, Vec2 at, double margin) {
  const Rect& p = plan.plot;
  return at.x >= p.x - margin && at.x <= p.right() + margin && at.y >= p.y - margin &&
         at.y <= p.bottom() + margin;
}

void drawObstacles(Canvas& canvas, const FigurePlan& plan) {
  canvas.beginGroup("obstacles");
  for (const validity::Box& box : plan.frame->obstacles) {
    if (const auto section = boxSection(box.lower, box.upper, plan.slice)) {
      canvas.rect(pixelRect(plan, *section), Style::filled(palette::kObstacle));
    }
  }
  canvas.endGroup();
}

// The planned dots of one kind of sample: off the slab (faded) or on it.
void drawSamples(Canvas& canvas, const FigurePlan& plan, bool on_slab) {
  canvas.beginGroup(on_slab ? "samples" : "samples.faded");
  canvas.dots(on_slab ? plan.slab_dots : plan.faded_dots, plan.sizes.sample_radius);
  canvas.endGroup();
}

void drawTree(Canvas& canvas, const FigurePlan& plan, bool on_slab) {
  canvas.beginGroup(on_slab ? "tree" : "tree.faded");
  const Rgba colour = on_slab ? palette::kTree : mix(palette::kTree, kWhite, kFade + 0.1);
  std::vector<Vec2> ends;
  for (const TreeEdge& e : plan.frame->tree) {
    const std::size_t a = plan.sampleAt(e.parent), b = plan.sampleAt(e.child);
    if ((plan.on_slab[a] != 0 && plan.on_slab[b] != 0) != on_slab) continue;
    ends.push_back(plan.toPixel(plan.frame->samples[a].x));
    ends.push_back(plan.toPixel(plan.frame->samples[b].x));
  }
  canvas.segments(ends, {colour, plan.sizes.tree_width});
  canvas.endGroup();
}

void drawQuery(Canvas& canvas, const FigurePlan& plan) {
  const Layers& on = plan.options.layers;
  const trace::RefinementStep& step = *plan.step;
  if (on.search_ellipse && plan.search_section) {
    canvas.beginGroup("search_ellipse");
    drawEllipse(canvas, plan, *plan.search_section,
                {palette::kSearchEllipse, plan.sizes.ellipse_width});
    canvas.endGroup();
  }
  // The charge set is drawn whatever the slab: it is what the frame is about.
  canvas.beginGroup("charges");
  for (const trace::Charge& c : step.charges) {
    const bool valid = c.sign > 0;
    if (valid ? !on.valid_samples : !on.invalid_samples) continue;
    const Vec2 at = plan.toPixel(plan.coordinates(c.id));
    if (visible(plan, at, plan.sizes.charge_radius)) drawChargeDot(canvas, at, valid, plan.sizes);
  }
  canvas.endGroup();
  if (on.charges) {
    canvas.beginGroup("charge_forces");
    for (const auto& arrow : plan.charge_arrows) {
      if (arrow)
        canvas.arrow(arrow->tail, arrow->tip, chargeArrowStyle(arrow->attracts, plan.sizes));
    }
    canvas.endGroup();
  }
  if (on.resultant && plan.resultant) {
    canvas.beginGroup("resultant");
    canvas.arrow(plan.resultant->tail, plan.resultant->tip, plan.sizes.resultant_arrow);
    canvas.endGroup();
  }
  canvas.beginGroup("query_vertex");
  canvas.circle(
      plan.toPixel(plan.frame->query->centre), 0.8 * plan.sizes.charge_radius,
      Style::filledOutlined(kWhite, {palette::kQueryVertex, 0.5 * plan.sizes.sample_radius}));
  canvas.endGroup();
}

}  // namespace

std::vector<Dot> sampleDots(const FigurePlan& plan, bool on_slab) {
  // The charge set is drawn on its own, over everything (drawQuery).
  std::unordered_set<trace::SampleId> charges;
  if (plan.step != nullptr) {
    for (const trace::Charge& c : plan.step->charges) charges.insert(c.id);
  }
  const Layers& on = plan.options.layers;
  const auto& samples = plan.frame->samples;
  // Room for every sample of the kind, put in place in one call: no regrowth, and no page
  // fault every 4 KiB (a big run's end has some 3 MB of dots).
  std::size_t kind = 0;
  for (const char c : plan.on_slab) kind += (c != 0) == on_slab ? 1 : 0;
  std::vector<Dot> dots;
  dots.reserve(kind);
  populateRoom(dots, kind);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const FrameSample& s = samples[i];
    if ((plan.on_slab[i] != 0) != on_slab || charges.count(s.id) != 0) continue;
    if (s.valid ? !on.valid_samples : !on.invalid_samples) continue;
    const Vec2 at = plan.toPixel(s.x);
    if (!visible(plan, at, plan.sizes.sample_radius)) continue;
    dots.push_back({at, sampleDotColour(s.valid, !on_slab)});
  }
  return dots;
}

void drawPlot(Canvas& canvas, const FigurePlan& plan) {
  const SliceFrame& f = *plan.frame;
  const Layers& on = plan.options.layers;
  canvas.pushClip(plan.plot);
  canvas.rect(plan.plot, Style::filled(palette::kFreeSpace));
  if (on.obstacles) drawObstacles(canvas, plan);
  // A zoomed or explicit window may reach past the bounds: show where they end.
  const PlaneBox bounds{plan.slice.project(f.lower), plan.slice.project(f.upper)};
  const PlaneBox& window = plan.transform.window();
  if (window.lower.x < bounds.lower.x || window.lower.y < bounds.lower.y ||
      window.upper.x > bounds.upper.x || window.upper.y > bounds.upper.y) {
    canvas.rect(pixelRect(plan, bounds),
                Style::outlined({palette::kInk, plan.sizes.tree_width, 0.3 * plan.sizes.font}));
  }

  if (on.informed_set && plan.informed_section) {
    canvas.beginGroup("informed_set");
    drawEllipse(canvas, plan, *plan.informed_section,
                {palette::kInformedSet, plan.sizes.informed_width, 0.4 * plan.sizes.font});
    canvas.endGroup();
  }

  const bool fade = plan.options.off_slab == OffSlab::kFade;
  if (fade) drawSamples(canvas, plan, false);
  if (on.tree) {
    if (fade) drawTree(canvas, plan, false);
    drawTree(canvas, plan, true);
  }
  if (on.path && f.path.size() >= 2) {
    canvas.beginGroup("path");
    std::vector<Vec2> points;
    for (trace::SampleId id : f.path) points.push_back(plan.toPixel(plan.coordinates(id)));
    canvas.polyline(points, {palette::kPath, plan.sizes.path_width});
    canvas.endGroup();
  }
  drawSamples(canvas, plan, true);
  if (plan.step != nullptr) drawQuery(canvas, plan);

  if (on.start_goal) {
    canvas.beginGroup("start_goal");
    drawStartMarker(canvas, plan.toPixel(f.start), plan.sizes);
    drawGoalMarker(canvas, plan.toPixel(f.goal), plan.sizes);
    canvas.endGroup();
  }
  canvas.popClip();
}

}  // namespace fdit::viz
