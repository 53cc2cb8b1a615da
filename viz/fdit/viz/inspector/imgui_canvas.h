#pragma once

#include <vector>

#include "fdit/viz/slice/canvas.h"

struct ImDrawList;

namespace fdit::viz {

class DotLayers;
struct InspectorFonts;

// The slice figure's Canvas on an ImGui draw list: the inspector's live view is drawn by the
// very code that writes the PNG and SVG figures. Page px map 1:1 to ImGui's screen units,
// shifted by `origin` (where the page's top left corner is on screen). Lines, fills and text
// are ImGui's own anti-aliased primitives; what ImGui lacks (dashes, ellipses, concave fills,
// rotated text) is built from them here. A layer of many dots is one picture from
// `dot_layers` when there is one (a disc for each as ImGui shapes otherwise).
class ImGuiCanvas final : public Canvas {
 public:
  // None is owned; all must outlive the canvas.
  ImGuiCanvas(ImDrawList* list, const InspectorFonts& fonts, Vec2 origin,
              DotLayers* dot_layers = nullptr);
  ~ImGuiCanvas() override;

  void line(Vec2 a, Vec2 b, const Stroke& stroke) override;
  void polyline(const std::vector<Vec2>& points, const Stroke& stroke) override;
  void segments(const std::vector<Vec2>& endpoints, const Stroke& stroke) override;
  void polygon(const std::vector<Vec2>& points, const Style& style) override;
  void rect(const Rect& r, const Style& style) override;
  void circle(Vec2 centre, double radius, const Style& style) override;
  void dots(const std::vector<Dot>& dots, double radius) override;
  void ellipse(Vec2 centre, double rx, double ry, double angle, const Style& style) override;
  void arrow(Vec2 tail, Vec2 tip, const ArrowStyle& style) override;
  void text(Vec2 anchor, std::string_view utf8, const TextStyle& style) override;
  void pushClip(const Rect& r) override;
  void popClip() override;
  void beginGroup(std::string_view name) override;
  void endGroup() override;

 private:
  enum class Scope { kClip, kGroup };
  void closeScope(Scope expected, const char* what);
  // Strokes an open or closed path of page points, dashed as the stroke says.
  void stroke(const std::vector<Vec2>& points, bool closed, const Stroke& stroke);
  void fill(const std::vector<Vec2>& points, const Rgba& colour);

  ImDrawList* list_;
  const InspectorFonts& fonts_;
  Vec2 origin_;
  DotLayers* dot_layers_;
  std::vector<Scope> scopes_;
};

}  // namespace fdit::viz
