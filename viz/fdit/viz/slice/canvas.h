#pragma once

// The drawing interface the slice figure is drawn against, once, whatever the output: the
// Cairo backend writes SVG and PNG from it, and an ImGui draw-list backend can sit behind it
// for the inspector, so a file and the live view cannot disagree. Coordinates are pixels
// (CSS px, 1/96 in) with the origin at the top left and y pointing down; a backend that
// rasterises at a higher DPI scales underneath.

#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "fdit/viz/common/palette.h"
#include "fdit/viz/slice/vec2.h"

namespace fdit::viz {

struct Stroke {
  Rgba colour;
  double width = 1;
  double dash = 0;  // length of each dash and of each gap, px; 0 draws a solid line
};

// What a closed shape is painted with: a fill, an outline, or both.
struct Style {
  std::optional<Rgba> fill;
  std::optional<Stroke> stroke;

  static Style filled(Rgba colour) { return {colour, std::nullopt}; }
  static Style outlined(Stroke stroke) { return {std::nullopt, stroke}; }
  static Style filledOutlined(Rgba colour, Stroke stroke) { return {colour, stroke}; }
};

// An arrow is one filled shape: a shaft of `shaft_width` ending in a triangular head.
struct ArrowStyle {
  Rgba colour;
  double shaft_width = 1.5;
  double head_length = 9;
  double head_width = 7;
};

// One disc of a layer of many drawn by `Canvas::dots`.
struct Dot {
  Vec2 centre;
  Rgba fill;
};

enum class HAlign { kLeft, kCentre, kRight };
enum class VAlign { kTop, kMiddle, kBaseline, kBottom };

struct TextStyle {
  double size = 12;  // font size, px
  Rgba colour{0, 0, 0};
  HAlign h_align = HAlign::kLeft;
  VAlign v_align = VAlign::kBaseline;
  bool bold = false;
  bool italic = false;
  double rotation = 0;  // radians, clockwise on the page (as `ellipse`), about the anchor
};

class Canvas {
 public:
  virtual ~Canvas() = default;

  virtual void line(Vec2 a, Vec2 b, const Stroke& stroke) = 0;
  virtual void polyline(const std::vector<Vec2>& points, const Stroke& stroke) = 0;
  // Separate segments (points 2i, 2i + 1) in one style: a whole layer of edges, which a
  // backend may draw as one element.
  virtual void segments(const std::vector<Vec2>& endpoints, const Stroke& stroke) = 0;
  virtual void polygon(const std::vector<Vec2>& points, const Style& style) = 0;
  virtual void rect(const Rect& r, const Style& style) = 0;
  virtual void circle(Vec2 centre, double radius, const Style& style) = 0;
  // Filled discs of one radius, in order (a later one covers an earlier): a whole layer of
  // sample dots, which a backend may draw as one picture. By default each is a `circle`.
  virtual void dots(const std::vector<Dot>& dots, double radius);
  // `angle`: radians from the canvas x axis to the `rx` axis; positive turns clockwise on the
  // page, as y points down (the convention of SVG and Cairo).
  virtual void ellipse(Vec2 centre, double rx, double ry, double angle, const Style& style) = 0;
  // Nothing is drawn for a zero-length arrow.
  virtual void arrow(Vec2 tail, Vec2 tip, const ArrowStyle& style) = 0;
  // `utf8` placed at `anchor` as the style's alignment says (the backend measures it).
  virtual void text(Vec2 anchor, std::string_view utf8, const TextStyle& style) = 0;

  // Clips everything drawn until the matching popClip to `r` (intersected with any outer clip).
  virtual void pushClip(const Rect& r) = 0;
  virtual void popClip() = 0;
  // Names a layer (e.g. "samples.valid"). Backends that can show layers use it; all of them
  // scope their drawing state to it.
  virtual void beginGroup(std::string_view name) = 0;
  virtual void endGroup() = 0;
};

// The outline of an arrow as one polygon (tail corners, shaft/head joints, tip), so that every
// backend draws the same shape. Empty when tail == tip. A head longer than 60 % of the arrow
// is shortened to that, so a short arrow is still recognisably an arrow.
std::vector<Vec2> arrowOutline(Vec2 tail, Vec2 tip, const ArrowStyle& style);

// Draws a picture of a given size in px onto a canvas. The same function feeds every output.
using DrawFunction = std::function<void(Canvas&)>;

// The page: width and height in CSS px (1/96 in). A PNG has width * dpi / 96 pixels across,
// so `dpi` sharpens a raster without changing the layout; SVG is resolution-free.
struct PageSize {
  double width = 1200;
  double height = 1200;
};
// Throws std::invalid_argument unless both sides are 1 to 100000 px.
void checkPageSize(PageSize page);

}  // namespace fdit::viz
