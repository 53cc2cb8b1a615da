#include "svg_scan.h"

#include <Eigen/Dense>
#include <cmath>
#include <regex>
#include <stdexcept>

namespace fdit::viz::test {
namespace {

std::optional<Rgba> colourIn(const std::string& style, const std::string& property) {
  const std::regex pattern(property + R"(:rgb\(([-0-9.]+)%,([-0-9.]+)%,([-0-9.]+)%\))");
  std::smatch m;
  if (!std::regex_search(style, m, pattern)) return std::nullopt;
  return Rgba{std::stod(m[1]) / 100, std::stod(m[2]) / 100, std::stod(m[3]) / 100};
}

Vec2 bezier(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double t) {
  const double u = 1 - t;
  return a * (u * u * u) + b * (3 * u * u * t) + c * (3 * u * t * t) + d * (t * t * t);
}

void parsePathData(const std::string& d, SvgPath& path) {
  std::size_t i = 0;
  Vec2 current;
  auto number = [&]() {
    while (i < d.size() && (d[i] == ' ' || d[i] == ',')) ++i;
    std::size_t used = 0;
    const double v = std::stod(d.substr(i), &used);
    i += used;
    return v;
  };
  auto point = [&]() {
    const double x = number();
    return Vec2{x, number()};
  };
  while (i < d.size()) {
    const char c = d[i];
    if (c == ' ') {
      ++i;
      continue;
    }
    ++i;
    path.commands += c;
    if (c == 'M' || c == 'L') {
      current = point();
      path.points.push_back(current);
      path.on_curve.push_back(current);
    } else if (c == 'C') {
      const Vec2 b = point(), cc = point(), e = point();
      path.points.insert(path.points.end(), {b, cc, e});
      for (double t : {0.25, 0.5, 0.75}) path.on_curve.push_back(bezier(current, b, cc, e, t));
      path.on_curve.push_back(e);
      current = e;
    } else if (c != 'Z') {
      throw std::runtime_error(std::string("unexpected path command ") + c);
    }
  }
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
  // The body is what follows the last </defs> (glyph symbols and clip paths are inside defs).
  const std::size_t defs_end = text.rfind("</defs>");
  const std::string body = defs_end == std::string::npos ? text : text.substr(defs_end);
  const std::regex element(R"re(<path style="([^"]*)" d="([^"]*)"[^>]*/>)re");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), element);
       it != std::sregex_iterator(); ++it) {
    SvgPath path;
    const std::string style = (*it)[1];
    if (style.find("fill:none") == std::string::npos) path.fill = colourIn(style, "fill");
    if (style.find("stroke:none") == std::string::npos) {
      path.stroke = colourIn(style, "stroke");
      std::smatch w;
      if (std::regex_search(style, w, std::regex(R"(stroke-width:([0-9.]+))"))) {
        path.stroke_width = std::stod(w[1]);
      }
    }
    parsePathData((*it)[2], path);
    doc.paths.push_back(std::move(path));
  }
  return doc;
}

bool sameColour(const Rgba& a, const Rgba& b, double tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

namespace {

// Cairo closes a path with "Z" and a move back to its start: "M C ... C Z M".
std::string withoutClose(const std::string& commands) {
  std::string c = commands;
  if (c.size() >= 2 && c.compare(c.size() - 2, 2, "ZM") == 0) c.resize(c.size() - 2);
  if (!c.empty() && c.back() == 'Z') c.pop_back();
  return c;
}

}  // namespace

bool isCurveLoop(const SvgPath& p) {
  const std::string c = withoutClose(p.commands);
  if (c.size() < 3 || c[0] != 'M' || c.find_first_not_of('C', 1) != std::string::npos) return false;
  const std::size_t curves = c.size() - 1;  // the last curve ends at point 3 * curves
  return (p.points.front() - p.points[3 * curves]).length() < 1e-3;
}

bool isPolygon(const SvgPath& p, std::size_t corners) {
  // M, then corners - 1 times L, then the close.
  const std::string c = withoutClose(p.commands);
  return c.size() == corners && c[0] == 'M' && c.find_first_not_of('L', 1) == std::string::npos;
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
