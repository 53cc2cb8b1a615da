#include "fdit/viz/inspector/imgui_canvas.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fdit/viz/inspector/dot_layers.h"
#include "fdit/viz/inspector/inspector_fonts.h"
#include "fdit/viz/inspector/polygon_fill.h"

namespace fdit::viz {
namespace {

ImU32 colourOf(const Rgba& c, double alpha_scale = 1) {
  auto byte = [](double v) {
    return static_cast<ImU32>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  };
  return IM_COL32(byte(c.r), byte(c.g), byte(c.b), byte(c.a * alpha_scale));
}

// Points around an ellipse, clockwise on the page (ImGui's anti-aliased fill wants that
// order), a segment every 3 px or so.
std::vector<Vec2> ellipsePoints(Vec2 centre, double rx, double ry, double angle) {
  const int n = std::clamp(static_cast<int>(std::ceil(M_PI * (rx + ry) / 3)), 16, 360);
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const double x = rx * std::cos(t), y = ry * std::sin(t);
    points.push_back({centre.x + c * x - s * y, centre.y + s * x + c * y});
  }
  return points;
}

// The dashes of a path: pieces `dash` long, `dash` apart, each a polyline (a dash may turn a
// corner), as Cairo dashes with one length for both.
std::vector<std::vector<Vec2>> dashesOf(const std::vector<Vec2>& path, double dash) {
  std::vector<std::vector<Vec2>> dashes;
  bool on = true;
  double left = dash;  // of the current dash or gap
  std::vector<Vec2> current{path.front()};
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    Vec2 a = path[i];
    const Vec2 b = path[i + 1];
    double length = (b - a).length();
    while (length > left) {
      const Vec2 cut = a + (b - a) * (left / length);
      if (on) {
        current.push_back(cut);
        dashes.push_back(std::move(current));
      }
      current = {cut};
      on = !on;
      length -= left;
      left = dash;
      a = cut;
    }
    left -= length;
    if (on) current.push_back(b);
  }
  if (on && current.size() >= 2) dashes.push_back(std::move(current));
  return dashes;
}

}  // namespace

ImGuiCanvas::ImGuiCanvas(ImDrawList* list, const InspectorFonts& fonts, Vec2 origin,
                         DotLayers* dot_layers)
    : list_(list), fonts_(fonts), origin_(origin), dot_layers_(dot_layers) {
  if (list_ == nullptr) throw std::invalid_argument("ImGuiCanvas needs a draw list");
}

ImGuiCanvas::~ImGuiCanvas() = default;

void ImGuiCanvas::stroke(const std::vector<Vec2>& points, bool closed, const Stroke& s) {
  if (points.size() < 2 || !(s.width > 0)) return;
  // ImGui draws nothing thinner than a pixel: a hairline is a pixel-wide line, as faint as
  // the coverage Cairo would give it.
  const double width = std::max(s.width, 1.0);
  const ImU32 colour = colourOf(s.colour, std::min(s.width, 1.0));
  std::vector<ImVec2> screen;
  auto draw = [&](const std::vector<Vec2>& piece, bool close) {
    screen.clear();
    for (const Vec2& p : piece) {
      screen.push_back(
          ImVec2(static_cast<float>(origin_.x + p.x), static_cast<float>(origin_.y + p.y)));
    }
    list_->AddPolyline(screen.data(), static_cast<int>(screen.size()), colour,
                       close ? ImDrawFlags_Closed : ImDrawFlags_None, static_cast<float>(width));
  };
  if (s.dash > 0) {
    std::vector<Vec2> path = points;
    if (closed) path.push_back(points.front());
    for (const auto& piece : dashesOf(path, s.dash)) draw(piece, false);
    return;
  }
  draw(points, closed);
  // Cairo joins and caps a solid line round; ImGui cuts it square. On a thick line the
  // difference shows, so round it with discs.
  if (width >= 2.5) {
    const float radius = static_cast<float>(width / 2);
    const std::size_t from = closed ? 0 : 1, to = closed ? points.size() : points.size() - 1;
    for (std::size_t i = from; i < to; ++i) {
      list_->AddCircleFilled(ImVec2(static_cast<float>(origin_.x + points[i].x),
                                    static_cast<float>(origin_.y + points[i].y)),
                             radius, colour);
    }
    if (!closed) {
      for (const Vec2& p : {points.front(), points.back()}) {
        list_->AddCircleFilled(
            ImVec2(static_cast<float>(origin_.x + p.x), static_cast<float>(origin_.y + p.y)),
            radius, colour);
      }
    }
  }
}

void ImGuiCanvas::fill(const std::vector<Vec2>& points, const Rgba& fill_colour) {
  if (points.size() < 3) return;
  const ImU32 colour = colourOf(fill_colour);
  std::vector<ImVec2> screen;
  screen.reserve(points.size());
  for (const Vec2& p : points) {
    screen.push_back(
        ImVec2(static_cast<float>(origin_.x + p.x), static_cast<float>(origin_.y + p.y)));
  }
  if (isConvex(points)) {
    if (signedArea2(points) < 0) std::reverse(screen.begin(), screen.end());
    list_->AddConvexPolyFilled(screen.data(), static_cast<int>(screen.size()), colour);
    return;
  }
  // A concave shape: its triangles filled hard-edged (anti-aliased ones would leave faint
  // seams between them), then one anti-aliased hairline round it smooths the edge.
  const ImDrawListFlags flags = list_->Flags;
  list_->Flags &= ~ImDrawListFlags_AntiAliasedFill;
  for (const auto& t : triangulate(points)) {
    const ImVec2 corners[3] = {screen[static_cast<std::size_t>(t[0])],
                               screen[static_cast<std::size_t>(t[1])],
                               screen[static_cast<std::size_t>(t[2])]};
    list_->AddConvexPolyFilled(corners, 3, colour);
  }
  list_->Flags = flags;
  list_->AddPolyline(screen.data(), static_cast<int>(screen.size()), colour, ImDrawFlags_Closed,
                     1.0f);
}

void ImGuiCanvas::line(Vec2 a, Vec2 b, const Stroke& s) {
  stroke({a, b}, false, s);
}

void ImGuiCanvas::polyline(const std::vector<Vec2>& points, const Stroke& s) {
  stroke(points, false, s);
}

void ImGuiCanvas::segments(const std::vector<Vec2>& endpoints, const Stroke& s) {
  for (std::size_t i = 0; i + 1 < endpoints.size(); i += 2) {
    stroke({endpoints[i], endpoints[i + 1]}, false, s);
  }
}

void ImGuiCanvas::polygon(const std::vector<Vec2>& points, const Style& style) {
  if (style.fill) fill(points, *style.fill);
  if (style.stroke) stroke(points, true, *style.stroke);
}

void ImGuiCanvas::rect(const Rect& r, const Style& style) {
  if (style.fill) {
    list_->AddRectFilled(
        ImVec2(static_cast<float>(origin_.x + r.x), static_cast<float>(origin_.y + r.y)),
        ImVec2(static_cast<float>(origin_.x + r.right()),
               static_cast<float>(origin_.y + r.bottom())),
        colourOf(*style.fill));
  }
  // Centred on the rectangle's edge, as Cairo strokes it (ImGui's AddRect insets half a px).
  if (style.stroke) {
    stroke({{r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}}, true,
           *style.stroke);
  }
}

void ImGuiCanvas::circle(Vec2 centre, double radius, const Style& style) {
  if (!(radius > 0)) return;
  const ImVec2 c(static_cast<float>(origin_.x + centre.x),
                 static_cast<float>(origin_.y + centre.y));
  if (style.fill) list_->AddCircleFilled(c, static_cast<float>(radius), colourOf(*style.fill));
  if (style.stroke && style.stroke->dash <= 0 && style.stroke->width >= 1) {
    list_->AddCircle(c, static_cast<float>(radius), colourOf(style.stroke->colour), 0,
                     static_cast<float>(style.stroke->width));
  } else if (style.stroke) {
    stroke(ellipsePoints(centre, radius, radius, 0), true, *style.stroke);
  }
}

void ImGuiCanvas::dots(const std::vector<Dot>& dots, double radius) {
  // A few dots cost less as shapes than as a picture to rasterise and upload.
  constexpr std::size_t kFewest = 64;
  if (dot_layers_ == nullptr || dots.size() < kFewest || !(radius > 0)) {
    Canvas::dots(dots, radius);
    return;
  }
  // The picture covers what the clip lets show of the dots, in the framebuffer's pixels (a
  // window on a dense screen has more of them than ImGui has units).
  const ImVec2 scale2 = ImGui::GetIO().DisplayFramebufferScale;
  const DotPlacement placement{origin_, scale2.x > 0 ? static_cast<double>(scale2.x) : 1.0};
  const ImVec2 lo = list_->GetClipRectMin(), hi = list_->GetClipRectMax();
  const int x0 = static_cast<int>(std::floor(lo.x * placement.scale));
  const int y0 = static_cast<int>(std::floor(lo.y * placement.scale));
  const PixelArea clip{x0, y0, static_cast<int>(std::ceil(hi.x * placement.scale)) - x0,
                       static_cast<int>(std::ceil(hi.y * placement.scale)) - y0};
  const PixelArea area = intersect(clip, dotsBounds(dots, radius, placement));
  if (area.width <= 0 || area.height <= 0) return;
  const std::uint32_t texture = dot_layers_->texture(dots, radius, placement, area);
  const auto unit = [&](int px) { return static_cast<float>(px / placement.scale); };
  list_->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture)),
                  ImVec2(unit(area.x0), unit(area.y0)),
                  ImVec2(unit(area.x0 + area.width), unit(area.y0 + area.height)));
}

void ImGuiCanvas::ellipse(Vec2 centre, double rx, double ry, double angle, const Style& style) {
  if (!(rx > 0) || !(ry > 0)) return;
  const std::vector<Vec2> points = ellipsePoints(centre, rx, ry, angle);
  if (style.fill) fill(points, *style.fill);
  if (style.stroke) stroke(points, true, *style.stroke);
}

void ImGuiCanvas::arrow(Vec2 tail, Vec2 tip, const ArrowStyle& style) {
  fill(arrowOutline(tail, tip, style), style.colour);
}

void ImGuiCanvas::text(Vec2 anchor, std::string_view utf8, const TextStyle& style) {
  if (utf8.empty() || !(style.size > 0)) return;
  const float size = static_cast<float>(style.size * fonts_.line_per_em);
  ImFont* font = fonts_.figureFont(size, style.bold, style.italic);
  if (font == nullptr) font = ImGui::GetFont();
  const char* begin = utf8.data();
  const char* end = begin + utf8.size();
  const double width = font->CalcTextSizeA(size, FLT_MAX, 0, begin, end).x;
  const double scale = size / font->FontSize;
  const double ascent = font->Ascent * scale, descent = -font->Descent * scale;
  double dx = 0, baseline = 0;  // from the anchor, in the text's own (rotated) frame
  switch (style.h_align) {
    case HAlign::kLeft:
      break;
    case HAlign::kCentre:
      dx = -width / 2;
      break;
    case HAlign::kRight:
      dx = -width;
      break;
  }
  switch (style.v_align) {
    case VAlign::kBaseline:
      break;
    case VAlign::kTop:
      baseline = ascent;
      break;
    case VAlign::kMiddle:
      baseline = (ascent - descent) / 2;
      break;
    case VAlign::kBottom:
      baseline = -descent;
      break;
  }
  const Vec2 at = origin_ + anchor;
  const int first = list_->VtxBuffer.Size;
  list_->AddText(
      font, size,
      ImVec2(static_cast<float>(at.x + dx), static_cast<float>(at.y + baseline - ascent)),
      colourOf(style.colour), begin, end);
  if (style.rotation == 0) return;
  // ImGui has no rotated text: turn the glyphs' vertices about the anchor.
  const double c = std::cos(style.rotation), s = std::sin(style.rotation);
  for (int i = first; i < list_->VtxBuffer.Size; ++i) {
    ImVec2& p = list_->VtxBuffer[i].pos;
    const double x = p.x - at.x, y = p.y - at.y;
    p = ImVec2(static_cast<float>(at.x + c * x - s * y), static_cast<float>(at.y + s * x + c * y));
  }
}

void ImGuiCanvas::closeScope(Scope expected, const char* what) {
  if (scopes_.empty() || scopes_.back() != expected) {
    throw std::logic_error(std::string("ImGuiCanvas::") + what +
                           " does not close the innermost open clip or group");
  }
  scopes_.pop_back();
}

void ImGuiCanvas::pushClip(const Rect& r) {
  list_->PushClipRect(
      ImVec2(static_cast<float>(origin_.x + r.x), static_cast<float>(origin_.y + r.y)),
      ImVec2(static_cast<float>(origin_.x + r.right()), static_cast<float>(origin_.y + r.bottom())),
      true);
  scopes_.push_back(Scope::kClip);
}

void ImGuiCanvas::popClip() {
  closeScope(Scope::kClip, "popClip");
  list_->PopClipRect();
}

// ImGui has no layers to name; a group only has to open and close in order.
void ImGuiCanvas::beginGroup(std::string_view /*name*/) {
  scopes_.push_back(Scope::kGroup);
}

void ImGuiCanvas::endGroup() {
  closeScope(Scope::kGroup, "endGroup");
}

}  // namespace fdit::viz
