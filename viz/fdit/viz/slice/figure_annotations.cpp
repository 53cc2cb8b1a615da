#include <algorithm>
#include <cmath>

#include "fdit/viz/slice/figure_drawing.h"

namespace fdit::viz {
void drawAxes(Canvas& canvas, const FigurePlan& plan) {
  const Rect& p = plan.plot;
  const double font = plan.sizes.font;
  const double tick = 0.3 * font, tick_font = plan.sizes.tick_text;
  const Stroke ink{palette::kInk, std::max(1.0, font / 24)};
  canvas.beginGroup("axes");
  canvas.rect(p, Style::outlined(ink));
  const PlaneBox& window = plan.transform.window();
  TextStyle label{tick_font, palette::kInk};

  const auto xs = niceTicks(window.lower.x, window.upper.x, 5);
  const double x_step = xs.size() > 1 ? xs[1] - xs[0] : 1;
  label.h_align = HAlign::kCentre;
  label.v_align = VAlign::kTop;
  for (double t : xs) {
    const double x = plan.transform({t, window.lower.y}).x;
    canvas.line({x, p.bottom()}, {x, p.bottom() + tick}, ink);
    canvas.text({x, p.bottom() + tick + 0.1 * font}, tickLabel(t, x_step), label);
  }
  const auto ys = niceTicks(window.lower.y, window.upper.y, 5);
  const double y_step = ys.size() > 1 ? ys[1] - ys[0] : 1;
  double widest = 0;
  label.h_align = HAlign::kRight;
  label.v_align = VAlign::kMiddle;
  for (double t : ys) {
    const double y = plan.transform({window.lower.x, t}).y;
    canvas.line({p.x - tick, y}, {p.x, y}, ink);
    const std::string text = tickLabel(t, y_step);
    widest = std::max(widest, estimateTextWidth(text, tick_font));
    canvas.text({p.x - tick - 0.2 * font, y}, text, label);
  }

  TextStyle title{plan.sizes.axis_title_text, palette::kInk, HAlign::kCentre, VAlign::kTop};
  title.italic = true;
  canvas.text({p.centre().x, p.bottom() + tick + 0.25 * font + 1.2 * tick_font},
              plan.axisName(plan.slice.axis_x), title);
  title.v_align = VAlign::kBottom;
  title.rotation = -M_PI / 2;  // reads upwards
  canvas.text({p.x - tick - 0.4 * font - widest, p.centre().y}, plan.axisName(plan.slice.axis_y),
              title);
  canvas.endGroup();
}

void drawLegend(Canvas& canvas, const FigurePlan& plan, const std::vector<LegendItem>& items) {
  using Symbol = LegendItem::Symbol;
  const double f = plan.sizes.legend_text;
  FigureSizes marks = plan.sizes;  // legend dots a little larger than the plot's, to be seen
  marks.sample_radius = std::max(marks.sample_radius * 1.5, 0.22 * f);
  marks.charge_radius = 1.5 * marks.sample_radius;
  const Vec2 half{0.95 * f, 0};
  canvas.beginGroup("legend");
  for (const LegendItem& item : items) {
    const Vec2 c = item.symbol_centre;
    switch (item.symbol) {
      case Symbol::kValid:
        drawSampleDot(canvas, c, true, false, marks);
        break;
      case Symbol::kInvalid:
        drawSampleDot(canvas, c, false, false, marks);
        break;
      case Symbol::kResultant:
        canvas.arrow(c - half, c + half, plan.sizes.resultant_arrow);
        break;
      case Symbol::kCharges: {
        const Vec2 up{0, 0.22 * f};
        canvas.arrow(c - half - up, c + half - up, chargeArrowStyle(true, plan.sizes));
        canvas.arrow(c + half + up, c - half + up, chargeArrowStyle(false, plan.sizes));
        break;
      }
      case Symbol::kSearchEllipse:
        canvas.ellipse(c, half.x, 0.45 * f, 0,
                       Style::outlined({palette::kSearchEllipse, plan.sizes.ellipse_width}));
        break;
      case Symbol::kInformedSet:
        canvas.ellipse(
            c, half.x, 0.45 * f, 0,
            Style::outlined({palette::kInformedSet, plan.sizes.informed_width, 0.25 * f}));
        break;
      case Symbol::kTree:
        canvas.line(c - half, c + half, {palette::kTree, plan.sizes.tree_width});
        break;
      case Symbol::kPath:
        canvas.line(c - half, c + half, {palette::kPath, plan.sizes.path_width});
        break;
      case Symbol::kStart:
        drawStartMarker(canvas, c, plan.sizes);
        break;
      case Symbol::kGoal:
        drawGoalMarker(canvas, c, plan.sizes);
        break;
    }
    canvas.text(item.label_anchor, item.label, {f, palette::kInk, HAlign::kLeft, VAlign::kMiddle});
  }
  canvas.endGroup();
}

void drawCaption(Canvas& canvas, const FigurePlan& plan) {
  const Rect& box = plan.caption;
  const double line_height =
      box.height / static_cast<double>(std::max<std::size_t>(1, plan.caption_lines.size()));
  canvas.beginGroup("caption");
  for (std::size_t i = 0; i < plan.caption_lines.size(); ++i) {
    const std::string& line = plan.caption_lines[i];
    // A line that would overflow the page is set smaller rather than cut.
    const double fits = box.width / std::max(1.0, estimateTextWidth(line, plan.sizes.caption_text));
    TextStyle style{plan.sizes.caption_text * std::min(1.0, fits), palette::kInk, HAlign::kCentre,
                    VAlign::kMiddle};
    style.bold = i == 0 && !plan.frame->title.empty();
    canvas.text({box.centre().x, box.y + (static_cast<double>(i) + 0.5) * line_height}, line,
                style);
  }
  canvas.endGroup();
}

}  // namespace fdit::viz
