#include "fdit/viz/arm3d/query_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "fdit/viz/slice/bar_panels.h"
#include "fdit/viz/slice/offset_canvas.h"
#include "fdit/viz/slice/text_width.h"

namespace fdit::viz {
namespace {

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// The line that says how the 3D marks were made, after the 2D figures' lines.
std::string viewLine(const QueryView& view) {
  std::string line = "tool points (carried box centre)";
  if (!view.search_tools.empty()) {
    line += " \u00B7 search area: " + std::to_string(view.search_tools.size()) +
            " configurations on the ellipsoid (\u03C1 = " + format("%.3g", view.radius) + ")";
  } else {
    line += " \u00B7 no ellipsoid in joint space for this step";
  }
  if (view.force_tip) {
    line += " \u00B7 F moves the tool " + format("%.3g", view.tool_speed) + " m per unit step";
  }
  return line;
}

double legendFont(double font) {
  return 0.68 * font;
}
double captionFont(double font) {
  return 0.72 * font;
}

void drawSymbol(Canvas& canvas, QueryLegendEntry::Symbol symbol, Vec2 c, double f) {
  using Symbol = QueryLegendEntry::Symbol;
  const Vec2 half{0.95 * f, 0};
  const double r = 0.32 * f;
  switch (symbol) {
    case Symbol::kValid:
      canvas.circle(c, r,
                    Style::filledOutlined(palette::kValidSample, {palette::kAttraction, 0.1 * f}));
      break;
    case Symbol::kInvalid:
      canvas.circle(c, r,
                    Style::filledOutlined(palette::kInvalidSample, {palette::kRepulsion, 0.1 * f}));
      break;
    case Symbol::kNeighbour:
      canvas.line(c - half, c + half, {{0.1, 0.1, 0.12}, 0.28 * f});
      break;
    case Symbol::kResultant:
      canvas.arrow(c - half, c + half, {palette::kResultantForce, 0.2 * f, 0.7 * f, 0.6 * f});
      break;
    case Symbol::kSearch:
      canvas.ellipse(c, half.x, 0.45 * f, 0,
                     Style::filledOutlined(mix(palette::kSearchEllipse, {1, 1, 1}, 0.55),
                                           {palette::kSearchEllipse, 0.1 * f}));
      break;
    case Symbol::kVertex:
      canvas.rect({c.x - 0.8 * f, c.y - 0.4 * f, 1.6 * f, 0.8 * f},
                  Style::filledOutlined({0.7, 0.7, 0.72}, {palette::kInk, 0.06 * f}));
      canvas.circle(c, 0.2 * f, Style::filled(palette::kQueryVertex));
      break;
    case Symbol::kGhost:
      canvas.rect({c.x - 0.8 * f, c.y - 0.4 * f, 1.6 * f, 0.8 * f},
                  Style::filled(mix(palette::kValidSample, {1, 1, 1}, 0.7)));
      canvas.rect({c.x, c.y - 0.4 * f, 0.8 * f, 0.8 * f},
                  Style::filled(mix(palette::kCollision, {1, 1, 1}, 0.3)));
      break;
  }
}

void drawLegendEntries(Canvas& canvas, const std::vector<QueryLegendEntry>& entries,
                       const Rect& block, double font) {
  std::vector<std::string> labels;
  for (const auto& e : entries) labels.push_back(e.label);
  int rows = 0;
  const auto slots = flowLegendSlots(labels, block.x, block.width, block.y, font, rows);
  canvas.beginGroup("legend");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    drawSymbol(canvas, entries[i].symbol, slots[i].symbol_centre, font);
    canvas.text(slots[i].label_anchor, entries[i].label,
                {font, palette::kInk, HAlign::kLeft, VAlign::kMiddle});
  }
  canvas.endGroup();
}

double legendHeightOf(const std::vector<QueryLegendEntry>& entries, double width, double font) {
  std::vector<std::string> labels;
  for (const auto& e : entries) labels.push_back(e.label);
  int rows = 0;
  flowLegendSlots(labels, 0, width, 0, font, rows);
  return rows * legendRowHeight(font);
}

}  // namespace

std::vector<QueryLegendEntry> queryLegend(const QueryView& view, bool ghosts) {
  using Symbol = QueryLegendEntry::Symbol;
  std::vector<QueryLegendEntry> out;
  out.push_back({Symbol::kValid, "Valid Samples (Positive)"});
  out.push_back({Symbol::kInvalid, "Invalid Samples (Negative)"});
  if (view.force_tip) out.push_back({Symbol::kResultant, "Resultant Force (tool motion along F)"});
  out.push_back({Symbol::kVertex, "Query Vertex"});
  if (view.neighbour_links > 0) out.push_back({Symbol::kNeighbour, "Neighbours"});
  if (!view.search_tools.empty()) out.push_back({Symbol::kSearch, "Search Area"});
  if (ghosts) out.push_back({Symbol::kGhost, "Charge Robots (colliding bodies red)"});
  const double rounded = std::round(view.decades);
  out.push_back({Symbol::kValid, "Charge size: log\u2081\u2080 |F\u1D62|, " +
                                     std::to_string(static_cast<int>(rounded)) +
                                     (rounded == 1 ? " decade" : " decades")});
  return out;
}

QueryFigure::QueryFigure(const SliceFrame& frame, const QueryView& view, PageSize page,
                         QueryFigureParts parts, bool ghosts)
    : page_(page), parts_(parts) {
  checkPageSize(page);
  const trace::RefinementStep* step = frame.currentStep();
  if (step == nullptr) throw std::invalid_argument("a query figure needs a query moment");
  caption_ = momentCaption(frame);
  caption_.push_back(viewLine(view));
  legend_ = queryLegend(view, ghosts);
  resultant_ = step->resultant;
  if (drawsAsEllipsoid(step->ellipsoid)) {
    search_.emplace(ellipsoidOf(frame.query->centre, step->ellipsoid), step->ellipsoid);
  }
  const double w = page.width, h = page.height;
  font_ = std::min(w, h) / 36;
  const double pad = 0.6 * font_;
  double bottom = h - pad;
  if (parts_.bars && search_) {
    const double height = 4.8 * font_;
    bars_block_ = {pad, bottom - height, w - 2 * pad, height};
    bottom -= height + 0.4 * font_;
  }
  if (parts_.caption) {
    const double height = 1.35 * captionFont(font_) * static_cast<double>(caption_.size());
    caption_block_ = {pad, bottom - height, w - 2 * pad, height};
    bottom -= height + 0.3 * font_;
  }
  if (parts_.legend) {
    const double height = legendHeightOf(legend_, w - 2 * pad, legendFont(font_));
    legend_block_ = {pad, bottom - height, w - 2 * pad, height};
    bottom -= height + 0.3 * font_;
  }
  const double picture_height = std::floor(bottom);
  if (!(picture_height >= 16)) {
    throw std::invalid_argument("the page (" + std::to_string(static_cast<int>(w)) + " x " +
                                std::to_string(static_cast<int>(h)) +
                                " px) leaves no room for the 3D picture; make it larger");
  }
  picture_ = {0, 0, std::floor(w), picture_height};
}

void QueryFigure::drawAnnotations(Canvas& canvas) const {
  if (parts_.legend) drawLegend(canvas, legend_block_);
  if (parts_.caption) {
    const double line_height =
        caption_block_.height / static_cast<double>(std::max<std::size_t>(1, caption_.size()));
    canvas.beginGroup("caption");
    for (std::size_t i = 0; i < caption_.size(); ++i) {
      const double size = captionFont(font_);
      const double fits =
          caption_block_.width / std::max(1.0, estimateTextWidth(caption_[i], size));
      canvas.text({caption_block_.centre().x,
                   caption_block_.y + (static_cast<double>(i) + 0.5) * line_height},
                  caption_[i],
                  {size * std::min(1.0, fits), palette::kInk, HAlign::kCentre, VAlign::kMiddle});
    }
    canvas.endGroup();
  }
  if (bars_block_.height > 0 && search_) {
    const BarSizes sizes{font_, 0.55 * font_, 0.5 * font_};
    BarPanel extent = searchExtentBars(search_->first, search_->second);
    BarPanel force = resultantBars(resultant_);
    // Per joint here: the 2D figures' "axis" is a joint of the robot.
    extent.title.replace(extent.title.find("per axis"), 8, "per joint");
    force.title.replace(force.title.find("per axis"), 8, "per joint");
    drawBarPanels(canvas, bars_block_, {extent, force}, sizes);
  }
}

double QueryFigure::legendHeight(double width) const {
  return legendHeightOf(legend_, width, legendFont(font_));
}

void QueryFigure::drawLegend(Canvas& canvas, const Rect& block) const {
  drawLegendEntries(canvas, legend_, block, legendFont(font_));
}

Rect captionedPictureBlock(PageSize page, std::size_t lines) {
  const double font = std::min(page.width, page.height) / 36;
  const double height = lines == 0 ? 0 : 1.35 * captionFont(font) * lines + 0.9 * font;
  const double picture = std::floor(page.height - height);
  if (!(picture >= 16)) throw std::invalid_argument("the page leaves no room for the 3D picture");
  return {0, 0, std::floor(page.width), picture};
}

void drawCaptionLines(Canvas& canvas, PageSize page, const std::vector<std::string>& lines) {
  const Rect block = captionedPictureBlock(page, lines.size());
  const double font = std::min(page.width, page.height) / 36;
  const double size = captionFont(font), line_height = 1.35 * size;
  canvas.beginGroup("caption");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double fits =
        (page.width - 1.2 * font) / std::max(1.0, estimateTextWidth(lines[i], size));
    canvas.text({page.width / 2, block.bottom() + 0.45 * font + (i + 0.5) * line_height}, lines[i],
                {size * std::min(1.0, fits), palette::kInk, HAlign::kCentre, VAlign::kMiddle});
  }
  canvas.endGroup();
}

}  // namespace fdit::viz
