#include "support/svg_scan.h"

#include <Eigen/Dense>
#include <cmath>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace fdit::viz::test {
namespace {

std::optional<Rgba> colourOf(const std::string& value) {
  if (value.size() != 7 || value[0] != '#') return std::nullopt;
  auto channel = [&value](int i) {
    return std::stoi(value.substr(1 + 2 * i, 2), nullptr, 16) / 255.0;
  };
  return Rgba{channel(0), channel(1), channel(2)};
}

std::vector<std::pair<std::string, std::string>> attributesOf(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::regex pattern(R"re(([A-Za-z][-A-Za-z0-9]*)="([^"]*)")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern);
       it != std::sregex_iterator(); ++it) {
    out.emplace_back((*it)[1], (*it)[2]);
  }
  return out;
}

std::string get(const std::vector<std::pair<std::string, std::string>>& attributes,
                const std::string& name) {
  for (const auto& [n, v] : attributes) {
    if (n == name) return v;
  }
  return "";
}

double number(const std::vector<std::pair<std::string, std::string>>& attributes,
              const std::string& name) {
  const std::string v = get(attributes, name);
  return v.empty() ? 0.0 : std::stod(v);
}

std::vector<Vec2> pointList(const std::string& text) {
  std::vector<Vec2> out;
  std::istringstream in(text);
  std::string pair;
  while (in >> pair) {
    const auto comma = pair.find(',');
    out.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
  }
  return out;
}

// "M1 2L3 4M5 6L7 8": the letters and the points.
void pathData(const std::string& d, SvgPath& p) {
  std::size_t i = 0;
  while (i < d.size()) {
    const char c = d[i++];
    if (c == ' ') continue;
    p.commands += c;
    if (c == 'Z') continue;
    std::size_t used = 0;
    const double x = std::stod(d.substr(i), &used);
    i += used;
    const double y = std::stod(d.substr(i), &used);
    i += used;
    p.points.push_back({x, y});
  }
}

// The rotation in a transform="rotate(deg cx cy)", in radians.
double rotation(const std::string& transform) {
  std::smatch m;
  if (!std::regex_search(transform, m, std::regex(R"(rotate\(([-0-9.]+))"))) return 0;
  return std::stod(m[1]) * M_PI / 180;
}

std::string unescapeXml(std::string s) {
  const std::pair<const char*, const char*> entities[] = {
      {"&#160;", " "}, {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities) {
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + 1)) {
      s.replace(at, std::string(from).size(), to);
    }
  }
  return s;
}

}  // namespace

SvgDocument scanSvg(const std::string& text) {
  SvgDocument doc;
  std::smatch m;
  if (std::regex_search(text, m,
                        std::regex(R"re(<svg[^>]*width="([^"]*)"[^>]*height="([^"]*)")re"))) {
    doc.width = m[1];
    doc.height = m[2];
  }
  // Clip rectangles live in <defs>: they are not drawn.
  const std::string body = std::regex_replace(text, std::regex("<defs>.*?</defs>"), "");
  const std::regex element(
      R"re(<(circle|ellipse|polygon|polyline|line|path|rect|text|g)\b([^>]*?)(/?)>(?:([^<]*)</text>)?)re");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), element);
       it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1];
    const auto a = attributesOf((*it)[2]);
    if (name == "g") {
      if (!get(a, "class").empty()) doc.groups.push_back(get(a, "class"));
      continue;
    }
    if (name == "text") {
      SvgText t;
      t.text = unescapeXml((*it)[4]);
      t.at = {number(a, "x"), number(a, "y")};
      t.size = number(a, "font-size");
      t.fill = colourOf(get(a, "fill"));
      if (!get(a, "text-anchor").empty()) t.anchor = get(a, "text-anchor");
      t.bold = get(a, "font-weight") == "bold";
      t.italic = get(a, "font-style") == "italic";
      t.rotated = !get(a, "transform").empty();
      doc.texts.push_back(t);
      continue;
    }
    if (name == "rect" && get(a, "width") == "100%") continue;  // the page's backdrop
    SvgPath p;
    p.element = name;
    p.fill = colourOf(get(a, "fill"));
    p.stroke = colourOf(get(a, "stroke"));
    p.stroke_width = number(a, "stroke-width");
    p.dash = number(a, "stroke-dasharray");
    if (name == "circle" || name == "ellipse") {
      p.centre = {number(a, "cx"), number(a, "cy")};
      p.rx = name == "circle" ? number(a, "r") : number(a, "rx");
      p.ry = name == "circle" ? number(a, "r") : number(a, "ry");
      p.angle = rotation(get(a, "transform"));
      for (int k = 0; k < 36; ++k) {
        const double t = k * M_PI / 18, x = p.rx * std::cos(t), y = p.ry * std::sin(t);
        p.on_curve.push_back({p.centre.x + x * std::cos(p.angle) - y * std::sin(p.angle),
                              p.centre.y + x * std::sin(p.angle) + y * std::cos(p.angle)});
      }
    } else if (name == "polygon" || name == "polyline") {
      p.points = pointList(get(a, "points"));
      p.commands = "M" + std::string(p.points.size() - 1, 'L') + (name == "polygon" ? "Z" : "");
    } else if (name == "line") {
      p.points = {{number(a, "x1"), number(a, "y1")}, {number(a, "x2"), number(a, "y2")}};
      p.commands = "ML";
    } else if (name == "path") {
      pathData(get(a, "d"), p);
    } else {  // rect
      const double x = number(a, "x"), y = number(a, "y");
      const double w = number(a, "width"), h = number(a, "height");
      p.points = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
      p.commands = "MLLLZ";
    }
    doc.paths.push_back(std::move(p));
  }
  return doc;
}

bool sameColour(const Rgba& a, const Rgba& b, double tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

bool isRound(const SvgPath& p) {
  return p.element == "circle" || p.element == "ellipse";
}

bool isPolygon(const SvgPath& p, std::size_t corners) {
  return p.element == "polygon" && p.points.size() == corners;
}

std::size_t countFilled(const SvgDocument& doc, const Rgba& colour, bool (*shape)(const SvgPath&)) {
  std::size_t n = 0;
  for (const SvgPath& p : doc.paths) {
    if (p.fill && sameColour(*p.fill, colour) && shape(p)) ++n;
  }
  return n;
}

FittedEllipse fitEllipse(const std::vector<Vec2>& points) {
  // a x^2 + b xy + c y^2 + d x + e y + f = 0, least squares with |coefficients| = 1, on
  // coordinates centred and scaled for conditioning.
  Vec2 mean{0, 0};
  for (const Vec2& p : points) mean = mean + p;
  mean = mean * (1.0 / static_cast<double>(points.size()));
  double spread = 0;
  for (const Vec2& p : points) spread = std::max(spread, (p - mean).length());
  Eigen::MatrixXd design(points.size(), 6);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = (points[i].x - mean.x) / spread, y = (points[i].y - mean.y) / spread;
    design.row(static_cast<Eigen::Index>(i)) << x * x, x * y, y * y, x, y, 1;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(design, Eigen::ComputeFullV);
  const Eigen::VectorXd k = svd.matrixV().col(5);
  const double a = k[0], b = k[1] / 2, c = k[2], d = k[3] / 2, e = k[4] / 2, f = k[5];
  // Centre: gradient zero.
  const double det = a * c - b * b;
  const double x0 = (b * e - c * d) / det, y0 = (b * d - a * e) / det;
  const double value = a * x0 * x0 + 2 * b * x0 * y0 + c * y0 * y0 + 2 * d * x0 + 2 * e * y0 + f;
  const double mean_ev = (a + c) / 2, half_gap = std::hypot((a - c) / 2, b);
  const double l1 = mean_ev - half_gap, l2 = mean_ev + half_gap;  // |l1| < |l2| if a+c > 0
  double r1 = std::sqrt(-value / l1), r2 = std::sqrt(-value / l2);
  // Angle of the eigenvector of l1 (the larger radius when value and l have opposite signs).
  double angle = 0.5 * std::atan2(2 * b, a - c) + M_PI / 2;
  if (r2 > r1) {
    std::swap(r1, r2);
    angle -= M_PI / 2;
  }
  while (angle > M_PI / 2) angle -= M_PI;
  while (angle <= -M_PI / 2) angle += M_PI;
  FittedEllipse out;
  out.centre = {mean.x + x0 * spread, mean.y + y0 * spread};
  out.semi_major = r1 * spread;
  out.semi_minor = r2 * spread;
  out.angle = angle;
  return out;
}

}  // namespace fdit::viz::test
