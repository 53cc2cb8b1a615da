#include "fdit/viz/slice/svg_canvas.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "fdit/common/output_file.h"
#include "fdit/viz/common/markup_escape.h"

namespace fdit::viz {
namespace {

// DejaVu Sans's ascent and descent in em (hhea: 1901 and 483 of 2048 units), the numbers
// Cairo's font extents give, so text sits where the raster puts it.
constexpr double kAscent = 0.928, kDescent = 0.236;

void hexByte(std::string& out, double channel) {
  static const char* const kDigits = "0123456789abcdef";
  const long v = std::lround(std::fmax(0.0, std::fmin(1.0, channel)) * 255);
  out += kDigits[v >> 4];
  out += kDigits[v & 15];
}

// Group names such as "samples.faded" as class names: letters, digits, '-' and '_'.
std::string className(std::string_view name) {
  std::string c(name);
  for (char& ch : c) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '-';
  }
  return c;
}

}  // namespace

SvgCanvas::SvgCanvas(std::string& out) : out_(out) {}

void SvgCanvas::begin(PageSize page) {
  out_ += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"";
  out_ += " width=\"";
  number(page.width);
  out_ += "px\" height=\"";
  number(page.height);
  out_ += "px\" viewBox=\"0 0 ";
  number(page.width);
  out_ += ' ';
  number(page.height);
  // Round joins and caps everywhere, as the raster draws them.
  out_ +=
      "\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n<rect width=\"100%\" "
      "height=\"100%\" fill=\"#ffffff\"/>\n";
}

void SvgCanvas::end() {
  if (!scopes_.empty()) throw std::logic_error("SvgCanvas: a clip or group is still open");
  out_ += "</svg>\n";
}

// At 1/100 px, trailing zeros dropped: "12.5", "-3", "0.07".
void SvgCanvas::number(double v) {
  if (!std::isfinite(v)) v = 0;
  long long q = std::llround(v * 100);
  if (q < 0) {
    out_ += '-';
    q = -q;
  }
  char digits[24];
  const auto end = std::to_chars(digits, digits + sizeof digits, q / 100).ptr;
  out_.append(digits, end);
  const int frac = static_cast<int>(q % 100);
  if (frac != 0) {
    out_ += '.';
    out_ += static_cast<char>('0' + frac / 10);
    if (frac % 10 != 0) out_ += static_cast<char>('0' + frac % 10);
  }
}

void SvgCanvas::attribute(const char* name, double v) {
  out_ += ' ';
  out_ += name;
  out_ += "=\"";
  number(v);
  out_ += '"';
}

void SvgCanvas::points(const std::vector<Vec2>& ps) {
  out_ += " points=\"";
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (i) out_ += ' ';
    number(ps[i].x);
    out_ += ',';
    number(ps[i].y);
  }
  out_ += '"';
}

void SvgCanvas::colour(const char* name, const Rgba& c) {
  out_ += ' ';
  out_ += name;
  out_ += "=\"#";
  hexByte(out_, c.r);
  hexByte(out_, c.g);
  hexByte(out_, c.b);
  out_ += '"';
  if (c.a < 1) {
    out_ += ' ';
    out_ += name;
    attribute("-opacity", c.a);
  }
}

void SvgCanvas::stroke(const Stroke& s) {
  colour("stroke", s.colour);
  attribute("stroke-width", s.width);
  if (s.dash > 0) {
    attribute("stroke-dasharray", s.dash);
    out_ += " stroke-linecap=\"butt\"";
  }
}

void SvgCanvas::paint(const Style& style) {
  if (style.fill) {
    colour("fill", *style.fill);
  } else {
    out_ += " fill=\"none\"";
  }
  if (style.stroke) stroke(*style.stroke);
  out_ += "/>\n";
}

void SvgCanvas::line(Vec2 a, Vec2 b, const Stroke& s) {
  out_ += "<line";
  attribute("x1", a.x);
  attribute("y1", a.y);
  attribute("x2", b.x);
  attribute("y2", b.y);
  stroke(s);
  out_ += "/>\n";
}

void SvgCanvas::polyline(const std::vector<Vec2>& ps, const Stroke& s) {
  if (ps.size() < 2) return;
  out_ += "<polyline";
  points(ps);
  out_ += " fill=\"none\"";
  stroke(s);
  out_ += "/>\n";
}

void SvgCanvas::segments(const std::vector<Vec2>& endpoints, const Stroke& s) {
  if (endpoints.size() < 2) return;
  out_ += "<path d=\"";
  for (std::size_t i = 0; i + 1 < endpoints.size(); i += 2) {
    out_ += 'M';
    number(endpoints[i].x);
    out_ += ' ';
    number(endpoints[i].y);
    out_ += 'L';
    number(endpoints[i + 1].x);
    out_ += ' ';
    number(endpoints[i + 1].y);
  }
  out_ += "\" fill=\"none\"";
  stroke(s);
  out_ += "/>\n";
}

void SvgCanvas::polygon(const std::vector<Vec2>& ps, const Style& style) {
  if (ps.size() < 3) return;
  out_ += "<polygon";
  points(ps);
  paint(style);
}

void SvgCanvas::rect(const Rect& r, const Style& style) {
  out_ += "<rect";
  attribute("x", r.x);
  attribute("y", r.y);
  attribute("width", r.width);
  attribute("height", r.height);
  paint(style);
}

void SvgCanvas::circle(Vec2 centre, double radius, const Style& style) {
  out_ += "<circle";
  attribute("cx", centre.x);
  attribute("cy", centre.y);
  attribute("r", radius);
  paint(style);
}

void SvgCanvas::ellipse(Vec2 centre, double rx, double ry, double angle, const Style& style) {
  if (!(rx > 0) || !(ry > 0)) return;
  out_ += "<ellipse";
  attribute("cx", centre.x);
  attribute("cy", centre.y);
  attribute("rx", rx);
  attribute("ry", ry);
  if (angle != 0) {
    // SVG's rotate() turns clockwise on the page for positive degrees, as `angle` does.
    out_ += " transform=\"rotate(";
    number(angle * 180 / M_PI);
    out_ += ' ';
    number(centre.x);
    out_ += ' ';
    number(centre.y);
    out_ += ")\"";
  }
  paint(style);
}

void SvgCanvas::arrow(Vec2 tail, Vec2 tip, const ArrowStyle& style) {
  polygon(arrowOutline(tail, tip, style), Style::filled(style.colour));
}

void SvgCanvas::text(Vec2 anchor, std::string_view utf8, const TextStyle& style) {
  if (utf8.empty()) return;
  double dy = 0;
  switch (style.v_align) {
    case VAlign::kBaseline:
      break;
    case VAlign::kTop:
      dy = kAscent * style.size;
      break;
    case VAlign::kMiddle:
      dy = (kAscent - kDescent) / 2 * style.size;
      break;
    case VAlign::kBottom:
      dy = -kDescent * style.size;
      break;
  }
  // The offset is along the text's own up, so with a rotation it turns too.
  out_ += "<text";
  attribute("x", anchor.x);
  attribute("y", anchor.y + dy);
  if (style.rotation != 0) {
    out_ += " transform=\"rotate(";
    number(style.rotation * 180 / M_PI);
    out_ += ' ';
    number(anchor.x);
    out_ += ' ';
    number(anchor.y);
    out_ += ")\"";
  }
  attribute("font-size", style.size);
  out_ += " font-family=\"DejaVu Sans, sans-serif\"";
  if (style.bold) out_ += " font-weight=\"bold\"";
  if (style.italic) out_ += " font-style=\"italic\"";
  if (style.h_align == HAlign::kCentre) out_ += " text-anchor=\"middle\"";
  if (style.h_align == HAlign::kRight) out_ += " text-anchor=\"end\"";
  colour("fill", style.colour);
  out_ += '>';
  appendEscaped(out_, utf8, true);
  out_ += "</text>\n";
}

void SvgCanvas::pushClip(const Rect& r) {
  const std::string id = "clip" + std::to_string(++clips_);
  out_ += "<defs><clipPath id=\"" + id + "\"><rect";
  attribute("x", r.x);
  attribute("y", r.y);
  attribute("width", r.width);
  attribute("height", r.height);
  out_ += "/></clipPath></defs>\n<g clip-path=\"url(#" + id + ")\">\n";
  scopes_.push_back(Scope::kClip);
}

void SvgCanvas::popClip() {
  close(Scope::kClip, "popClip");
}

void SvgCanvas::beginGroup(std::string_view name) {
  out_ += "<g class=\"" + className(name) + "\">\n";
  scopes_.push_back(Scope::kGroup);
}

void SvgCanvas::endGroup() {
  close(Scope::kGroup, "endGroup");
}

void SvgCanvas::close(Scope expected, const char* what) {
  if (scopes_.empty() || scopes_.back() != expected) {
    throw std::logic_error(std::string("SvgCanvas::") + what +
                           " does not close the innermost open clip or group");
  }
  scopes_.pop_back();
  out_ += "</g>\n";
}

void writeSvg(std::ostream& out, PageSize page, const DrawFunction& draw) {
  checkPageSize(page);
  std::string text;
  text.reserve(1 << 16);
  SvgCanvas canvas(text);
  canvas.begin(page);
  draw(canvas);
  canvas.end();
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error("cannot write the SVG");
}

void writeSvgFile(const std::string& path, PageSize page, const DrawFunction& draw) {
  OutputFile file(path);
  writeSvg(file.stream(), page, draw);
  file.commit();
}

}  // namespace fdit::viz
