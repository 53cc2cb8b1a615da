#include "fdit/viz/plots/bench_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "fdit/common/infinity.h"
#include "fdit/viz/slice/cairo_output.h"
#include "fdit/viz/slice/plane_to_pixel.h"
#include "fdit/viz/slice/svg_canvas.h"
#include "fdit/viz/slice/text_width.h"

namespace fdit::viz {
namespace {

// Distinguishable on white and for the common colour blindnesses (Okabe and Ito's set).
constexpr Rgba kSeriesColours[] = {
    {0.00, 0.45, 0.70}, {0.84, 0.37, 0.00}, {0.00, 0.62, 0.45}, {0.80, 0.47, 0.65},
    {0.34, 0.71, 0.91}, {0.90, 0.62, 0.00}, {0.20, 0.20, 0.20}, {0.94, 0.89, 0.26},
};

Stroke gridStroke() {
  return {mix(palette::kInk, {1, 1, 1}, 0.85), 1};
}

std::string format(const char* pattern, double v) {
  char text[48];
  std::snprintf(text, sizeof text, pattern, v);
  return text;
}

// "1 ms", "10 ms", "300 ms", "1.2 s", ...: the log time axis's decades and its end.
std::string timeLabel(double t) {
  if (t < 1e-3 * 0.999) return format("%g \u00B5s", t * 1e6);
  if (t < 0.999) return format("%g ms", t * 1e3);
  return format("%g s", t);
}

// The smallest of 1, 2, 3 and 5 times a power of ten that is at least t: where a time axis
// that only has to reach t ends.
double roundTimeUp(double t) {
  const double decade = std::pow(10.0, std::floor(std::log10(t)));
  for (double m : {1.0, 2.0, 3.0, 5.0}) {
    if (m * decade >= t * (1 - 1e-9)) return m * decade;
  }
  return 10 * decade;
}

}  // namespace

std::vector<BenchSeries> benchSeries(const std::vector<bench::BenchRun>& runs,
                                     const std::string& problem) {
  std::vector<BenchSeries> series;
  std::map<std::string, std::size_t> at;
  for (const bench::BenchRun& r : runs) {
    if (r.problem != problem) continue;
    auto it = at.find(r.planner);
    if (it == at.end()) {
      it = at.emplace(r.planner, series.size()).first;
      series.push_back({r.planner, {}, {}});
    }
    series[it->second].runs.push_back(r.solved ? r.solutions : bench::SolutionHistory{});
    series[it->second].ends.push_back(r.wall_time);
  }
  return series;
}

Rgba BenchFigure::colourOf(std::size_t series) {
  return kSeriesColours[series % (sizeof kSeriesColours / sizeof kSeriesColours[0])];
}

BenchFigure::BenchFigure(std::vector<BenchSeries> series, double time_limit,
                         const BenchFigureOptions& options)
    : series_(std::move(series)), time_limit_(time_limit), options_(options) {
  if (series_.empty()) throw std::invalid_argument("a benchmark figure needs at least one planner");
  if (!(time_limit_ > 0)) throw std::invalid_argument("the time limit must be positive");
  checkPageSize(options_.page);

  // The fewest runs whose order statistics make an interval at this confidence.
  for (std::size_t n = 1; n <= 100000 && min_runs_ == 0; ++n) {
    if (bench::medianInterval(n, options_.confidence)) min_runs_ = n;
  }
  // When each planner's runs stopped, and from the last of them where the time axis ends.
  double latest = 0;
  for (const BenchSeries& s : series_) {
    double first_end = time_limit_, last_end = s.runs.empty() ? time_limit_ : 0;
    for (std::size_t i = 0; i < s.runs.size(); ++i) {
      double end = i < s.ends.size() && s.ends[i] > 0 ? s.ends[i] : time_limit_;
      if (!s.runs[i].empty()) end = std::max(end, s.runs[i].back().first);
      end = std::min(end, time_limit_);  // a solve call returns a little after its limit
      first_end = std::min(first_end, end);
      last_end = std::max(last_end, end);
    }
    first_end_.push_back(first_end);
    last_end_.push_back(last_end);
    latest = std::max(latest, last_end);
  }
  t_hi_ = latest >= time_limit_ ? time_limit_ : std::min(time_limit_, roundTimeUp(latest));
  for (double& end : first_end_) end = std::min(end, t_hi_);

  // The statistics, and from them the axes' ranges.
  double first = t_hi_;
  std::vector<double> costs;
  for (std::size_t k = 0; k < series_.size(); ++k) {
    const BenchSeries& s = series_[k];
    curves_.push_back(bench::costCurve(s.runs, last_end_[k], options_.confidence));
    std::vector<double> t_init, c_init;
    for (const bench::SolutionHistory& run : s.runs) {
      if (run.empty() || run.front().first > time_limit_) continue;
      t_init.push_back(run.front().first);
      c_init.push_back(run.front().second);
      first = std::min(first, run.front().first);
    }
    solved_.push_back(t_init.size());
    banded_.push_back(bench::medianInterval(s.runs.size(), options_.confidence).has_value());
    armed_.push_back(bench::medianInterval(t_init.size(), options_.confidence).has_value());
    t_init_.push_back(bench::medianWithInterval(t_init, options_.confidence));
    c_init_.push_back(bench::medianWithInterval(c_init, options_.confidence));
    for (const bench::CurvePoint& p : curves_.back()) {
      for (double c : {p.cost.median, p.cost.lower, p.cost.upper}) {
        if (std::isfinite(c)) costs.push_back(c);
      }
    }
    for (double c : {c_init_.back().lower, c_init_.back().upper}) {
      if (std::isfinite(c)) costs.push_back(c);
    }
  }
  // From the decade below the earliest first solution, at most five decades under the end.
  t_lo_ = std::pow(10.0, std::floor(std::log10(std::max(first * 0.9, t_hi_ * 1e-5))));
  if (!(t_lo_ < t_hi_)) t_lo_ = t_hi_ / 10;
  if (!costs.empty()) {
    const auto [lo, hi] = std::minmax_element(costs.begin(), costs.end());
    const double margin = std::max(0.05 * (*hi - *lo), 1e-6 * std::max(1.0, *hi));
    c_lo_ = *lo - margin;
    c_hi_ = *hi + margin;
  }

  const double w = options_.page.width, h = options_.page.height;
  font_ = std::min(w, h) / 40;
  // Room on the right for the last time label, centred on the plot's edge.
  const double pad = font_, left = pad + 4.5 * font_, right = w - pad - 1.6 * font_;
  const double top = pad + (2.2 + 1.0 * static_cast<double>(subtitle().size())) * font_;
  legend_items_.clear();
  const int rows = flowLegend(left, right - left);
  const double legend_height = 2.2 * font_ * rows;
  const double available = h - top - legend_height - pad - 4.3 * font_ - 1.8 * font_;
  if (!(available > 160) || !(right - left > 200)) {
    throw std::invalid_argument("the page leaves no room for the plots; make it larger");
  }
  success_plot_ = {left, top, right - left, 0.3 * available};
  cost_plot_ = {left, success_plot_.bottom() + 1.8 * font_, right - left, 0.7 * available};
  legend_ = {left, cost_plot_.bottom() + 3.0 * font_, right - left, legend_height};
}

double BenchFigure::timeX(double t) const {
  const double u = (std::log10(std::max(t, t_lo_)) - std::log10(t_lo_)) /
                   (std::log10(t_hi_) - std::log10(t_lo_));
  return success_plot_.x + u * success_plot_.width;
}

double BenchFigure::costY(double c) const {
  const double u = (std::clamp(c, c_lo_, c_hi_) - c_lo_) / (c_hi_ - c_lo_);
  return cost_plot_.bottom() - u * cost_plot_.height;
}

Vec2 BenchFigure::successPixel(double time, double share) const {
  // 0 and 100 % a little inside the frame, so a curve along either stays visible.
  const double inset = 0.06 * success_plot_.height;
  return {timeX(time), success_plot_.bottom() - inset - share * (success_plot_.height - 2 * inset)};
}

Vec2 BenchFigure::costPixel(double time, double cost) const {
  return {timeX(time), costY(cost)};
}

std::vector<std::pair<double, std::string>> BenchFigure::timeLabels() const {
  const double size = 0.8 * font_, gap = 0.8 * font_;
  std::vector<std::pair<double, std::string>> labels;
  std::vector<std::pair<double, double>> taken;  // their x ranges, px
  const auto offer = [&](double t) {
    std::string text = timeLabel(t);
    const double x = timeX(t), half = estimateTextWidth(text, size) / 2;
    for (const auto& [left, right] : taken) {
      if (x - half < right + gap && x + half > left - gap) return;
    }
    taken.emplace_back(x - half, x + half);
    labels.emplace_back(t, std::move(text));
  };
  offer(t_hi_);  // first: how long the runs were is worth more than a decade beside it
  for (double t = t_lo_; t <= t_hi_ * 1.0001; t *= 10) offer(t);
  std::sort(labels.begin(), labels.end());
  return labels;
}

void BenchFigure::drawTimeAxis(Canvas& canvas, const Rect& plot, bool title) const {
  const Stroke grid = gridStroke();
  for (double t = t_lo_; t <= t_hi_ * 1.0001; t *= 10) {
    const double x = timeX(t);
    canvas.line({x, plot.y}, {x, plot.bottom()}, grid);
  }
  TextStyle label{0.8 * font_, palette::kInk, HAlign::kCentre, VAlign::kTop};
  for (const auto& [t, text] : timeLabels()) {
    canvas.text({timeX(t), plot.bottom() + 0.3 * font_}, text, label);
  }
  if (title) {
    label.size = 0.9 * font_;
    label.italic = true;
    canvas.text({plot.centre().x, plot.bottom() + 1.6 * font_}, "time (log scale)", label);
  }
}

void BenchFigure::closePanel(Canvas& canvas, const Rect& plot, const char* y_title) const {
  canvas.popClip();
  canvas.rect(plot, Style::outlined({palette::kInk, 1}));
  TextStyle title{0.9 * font_, palette::kInk, HAlign::kCentre, VAlign::kBottom};
  title.italic = true;
  title.rotation = -M_PI / 2;  // reads upwards
  canvas.text({plot.x - 3.4 * font_, plot.centre().y}, y_title, title);
  canvas.endGroup();
}

void BenchFigure::drawCurve(Canvas& canvas, const std::vector<Vec2>& line, std::size_t s) const {
  const Stroke solid{colourOf(s), 0.16 * font_};
  Stroke dashed = solid;
  dashed.dash = 0.5 * font_;
  const double split = timeX(first_end_[s]);
  std::vector<Vec2> before, after;
  for (const Vec2& p : line) {
    if (p.x <= split && after.empty()) {
      before.push_back(p);
      continue;
    }
    if (after.empty() && !before.empty()) {  // the segment across the split: cut it there
      const Vec2 a = before.back();
      const Vec2 cut{split, a.y + (split - a.x) / (p.x - a.x) * (p.y - a.y)};
      if (a.x < split) before.push_back(cut);
      after.push_back(cut);
    }
    after.push_back(p);
  }
  if (before.size() >= 2) canvas.polyline(before, solid);
  if (after.size() >= 2) canvas.polyline(after, dashed);
}

void BenchFigure::drawSuccess(Canvas& canvas) const {
  const Rect& p = success_plot_;
  canvas.beginGroup("success");
  canvas.rect(p, Style::filled({1, 1, 1}));
  drawTimeAxis(canvas, p, false);
  TextStyle tick{0.8 * font_, palette::kInk, HAlign::kRight, VAlign::kMiddle};
  const Stroke grid = gridStroke();
  for (int percent = 0; percent <= 100; percent += 50) {
    const double y = successPixel(t_lo_, percent / 100.0).y;
    canvas.line({p.x, y}, {p.right(), y}, grid);
    canvas.text({p.x - 0.4 * font_, y}, std::to_string(percent) + " %", tick);
  }
  canvas.pushClip({p.x - 2, p.y - 2, p.width + 4, p.height + 4});
  for (std::size_t s = 0; s < series_.size(); ++s) {
    std::vector<Vec2> line{successPixel(t_lo_, 0)};
    for (const bench::CurvePoint& c : curves_[s]) {
      line.push_back({timeX(c.time), line.back().y});
      line.push_back(successPixel(c.time, c.solved));
    }
    drawCurve(canvas, line, s);
  }
  closePanel(canvas, p, "solved");
}

void BenchFigure::drawCost(Canvas& canvas) const {
  const Rect& p = cost_plot_;
  canvas.beginGroup("cost");
  canvas.rect(p, Style::filled({1, 1, 1}));
  drawTimeAxis(canvas, p, true);
  const auto ticks = niceTicks(c_lo_, c_hi_, 6);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  TextStyle tick{0.8 * font_, palette::kInk, HAlign::kRight, VAlign::kMiddle};
  const Stroke grid = gridStroke();
  for (double c : ticks) {
    if (c < c_lo_ || c > c_hi_) continue;
    canvas.line({p.x, costY(c)}, {p.right(), costY(c)}, grid);
    canvas.text({p.x - 0.4 * font_, costY(c)}, tickLabel(c, step), tick);
  }
  canvas.pushClip(p);
  // Bands first, so every median line stays on top of every band; none where the runs are too
  // few for the interval (the subtitle says so).
  for (std::size_t s = 0; s < series_.size(); ++s) {
    if (!banded_[s]) continue;
    std::vector<Vec2> upper, lower;
    for (std::size_t i = 0; i < curves_[s].size(); ++i) {
      const bench::CurvePoint& c = curves_[s][i];
      if (!std::isfinite(c.cost.median)) continue;
      const double until = i + 1 < curves_[s].size() ? curves_[s][i + 1].time : c.time;
      // An infinite upper end (the interval's rank not yet solved) draws at the plot's top.
      for (double t : {c.time, until}) {
        upper.push_back({timeX(t), std::isfinite(c.cost.upper) ? costY(c.cost.upper) : p.y});
        lower.push_back({timeX(t), costY(c.cost.lower)});
      }
    }
    if (upper.empty()) continue;
    std::vector<Vec2> band = upper;
    band.insert(band.end(), lower.rbegin(), lower.rend());
    Rgba fill = colourOf(s);
    fill.a = 0.22;
    canvas.polygon(band, Style::filled(fill));
  }
  for (std::size_t s = 0; s < series_.size(); ++s) {
    std::vector<Vec2> line;
    for (std::size_t i = 0; i < curves_[s].size(); ++i) {
      const bench::CurvePoint& c = curves_[s][i];
      if (!std::isfinite(c.cost.median)) continue;
      const double until = i + 1 < curves_[s].size() ? curves_[s][i + 1].time : c.time;
      line.push_back(costPixel(c.time, c.cost.median));
      line.push_back(costPixel(until, c.cost.median));
    }
    if (line.size() >= 2) drawCurve(canvas, line, s);
  }
  // Initial solutions: median time and cost, arms to their intervals.
  for (std::size_t s = 0; s < series_.size(); ++s) {
    if (solved_[s] == 0) continue;
    const Stroke arm{mix(colourOf(s), palette::kInk, 0.35), 0.12 * font_};
    const Vec2 centre = costPixel(t_init_[s].median, c_init_[s].median);
    const double cap = 0.3 * font_;
    if (armed_[s]) {  // too few solved runs for the interval: the median alone
      const double x0 = timeX(t_init_[s].lower), x1 = timeX(t_init_[s].upper);
      const double y0 = costY(c_init_[s].lower), y1 = costY(c_init_[s].upper);
      canvas.line({x0, centre.y}, {x1, centre.y}, arm);
      canvas.line({centre.x, y0}, {centre.x, y1}, arm);
      for (double x : {x0, x1}) canvas.line({x, centre.y - cap}, {x, centre.y + cap}, arm);
      for (double y : {y0, y1}) canvas.line({centre.x - cap, y}, {centre.x + cap, y}, arm);
    }
    canvas.circle(centre, 0.32 * font_, Style::filledOutlined(colourOf(s), {palette::kInk, 1}));
  }
  closePanel(canvas, p, "median cost");
}

std::string BenchFigure::legendLabel(std::size_t s) const {
  return series_[s].label + " (" + std::to_string(solved_[s]) + "/" +
         std::to_string(series_[s].runs.size()) + " solved)";
}

int BenchFigure::flowLegend(double left, double width) {
  // Items left to right, a new row when the next would pass the right edge.
  const double line = 2 * font_, gap = 0.5 * font_, spacing = 1.5 * font_;
  double x = left;
  int row = 0;
  for (std::size_t s = 0; s < series_.size(); ++s) {
    const double item = line + gap + estimateTextWidth(legendLabel(s), 0.85 * font_);
    if (x > left && x + item > left + width) {
      x = left;
      ++row;
    }
    legend_items_.push_back({x, static_cast<double>(row)});
    x += item + spacing;
  }
  return row + 1;
}

void BenchFigure::drawLegend(Canvas& canvas) const {
  canvas.beginGroup("legend");
  TextStyle label{0.85 * font_, palette::kInk, HAlign::kLeft, VAlign::kMiddle};
  for (std::size_t s = 0; s < series_.size(); ++s) {
    const double x = legend_items_[s].x;
    const double y = legend_.y + (legend_items_[s].y + 0.5) * 2.2 * font_;
    canvas.line({x, y}, {x + 2 * font_, y}, {colourOf(s), 0.16 * font_});
    canvas.text({x + 2.5 * font_, y}, legendLabel(s), label);
  }
  canvas.endGroup();
}

std::vector<std::string> BenchFigure::subtitle() const {
  const std::string percent = format("%g", 100 * options_.confidence) + " %";
  const std::string need =
      "a " + percent + " interval needs " + std::to_string(min_runs_) + " runs";
  std::vector<std::string> lines;
  if (std::any_of(first_end_.begin(), first_end_.end(),
                  [this](double end) { return end < t_hi_ * (1 - 1e-9); })) {
    lines.push_back(
        "each curve stops where its planner's last run ended; dashed from where its first run "
        "ended");
  }
  if (std::none_of(banded_.begin(), banded_.end(), [](bool b) { return b; })) {
    lines.insert(lines.begin(),
                 "medians only: " + need + " a planner, and these have fewer (no bands, no arms)");
    return lines;
  }
  lines.insert(lines.begin(), "bands: " + percent +
                                  " interval of the median cost; crosses: median initial "
                                  "solution, arms its " +
                                  percent + " intervals");
  std::string few, unarmed;
  for (std::size_t s = 0; s < series_.size(); ++s) {
    const std::string runs = series_[s].label + " (" + std::to_string(series_[s].runs.size()) + ")";
    if (!banded_[s]) few += (few.empty() ? "" : ", ") + runs;
    if (banded_[s] && !armed_[s] && solved_[s] > 0) {
      unarmed += (unarmed.empty() ? "" : ", ") + series_[s].label;
    }
  }
  std::string more;
  if (!few.empty()) more = "too few runs for a band or arms (" + need + "): " + few;
  if (!unarmed.empty()) {
    more += (more.empty() ? "" : "; ") + std::string("too few solved for arms: ") + unarmed;
  }
  if (!more.empty()) lines.insert(lines.begin() + 1, more);
  return lines;
}

void BenchFigure::draw(Canvas& canvas) const {
  canvas.rect({0, 0, options_.page.width, options_.page.height}, Style::filled({1, 1, 1}));
  std::size_t most = 0, fewest = series_.front().runs.size();
  for (const BenchSeries& s : series_) {
    most = std::max(most, s.runs.size());
    fewest = std::min(fewest, s.runs.size());
  }
  const std::string runs = fewest == most
                               ? std::to_string(most)
                               : std::to_string(fewest) + "\u2013" + std::to_string(most);
  const std::string limit = options_.batches > 0
                                ? std::to_string(options_.batches) + " batches each (at most " +
                                      format("%g", time_limit_) + " s)"
                                : format("%g", time_limit_) + " s each";
  const std::string title =
      (options_.title.empty() ? "" : options_.title + ": ") + runs + " runs a planner, " + limit;
  canvas.text({options_.page.width / 2, font_ * 1.8}, title,
              {1.0 * font_, palette::kInk, HAlign::kCentre, VAlign::kBaseline, true});
  const std::vector<std::string> lines = subtitle();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    canvas.text({options_.page.width / 2, font_ * (3.1 + 1.0 * static_cast<double>(i))}, lines[i],
                {0.75 * font_, palette::kInk, HAlign::kCentre, VAlign::kBaseline});
  }
  drawSuccess(canvas);
  drawCost(canvas);
  drawLegend(canvas);
}

void writeBenchFigure(const BenchFigure& figure, const std::string& path, double dpi) {
  const auto draw = [&figure](Canvas& c) { figure.draw(c); };
  const auto endsWith = [&path](const char* tail) {
    const std::string t(tail);
    return path.size() >= t.size() && path.compare(path.size() - t.size(), t.size(), t) == 0;
  };
  if (endsWith(".png")) {
    writePngFile(path, figure.page(), dpi, draw);
  } else if (endsWith(".svg")) {
    writeSvgFile(path, figure.page(), draw);
  } else if (endsWith(".pdf")) {
    writePdfFile(path, figure.page(), draw);
  } else {
    throw std::invalid_argument("a plot file must end in .png, .svg or .pdf: " + path);
  }
}

}  // namespace fdit::viz
