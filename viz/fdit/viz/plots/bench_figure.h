#pragma once

// The paper's Fig. 6 for one problem, drawn from benchmark runs alone (`fdit bench --plots`):
// above, the share of runs solved over time; below, the median best cost over time with its
// nonparametric 99 % interval shaded, and each planner's median initial solution (time, cost)
// as a cross whose arms are those medians' intervals. Time runs on a log axis, since initial
// solutions come in milliseconds and the limits are seconds. One colour per planner, in the
// order given. A planner's curves end where its last run ended (dashed from where its first one
// did, as from there on the runs that have stopped count with their final cost); the time
// axis ends at the time limit, or just after the last run's end when every run stopped before
// it (a batch limit).

#include <string>
#include <vector>

#include "fdit/bench/benchmark.h"
#include "fdit/bench/cost_curves.h"
#include "fdit/viz/slice/canvas.h"

namespace fdit::viz {

struct BenchSeries {
  std::string label;
  std::vector<bench::SolutionHistory> runs;  // every run, solved or not
  // Per run, when it stopped (seconds on its solutions' clock: the solve call's wall time).
  // A run without one (0, or none at all: a failed process, an older runs file) is taken to
  // have run to the time limit.
  std::vector<double> ends;
};

// The series of `problem`'s runs, one per planner label in first-seen order; a run ended at its
// wall_time.
std::vector<BenchSeries> benchSeries(const std::vector<bench::BenchRun>& runs,
                                     const std::string& problem);

struct BenchFigureOptions {
  PageSize page{900, 860};
  double confidence = 0.99;
  std::string title;  // default: the problem's name and the run count
  // The runs' batch limit (`--batches`), which ended them; 0: the time limit did. The title
  // says which, as the time axis is only this machine's.
  unsigned batches = 0;
};

class BenchFigure {
 public:
  // std::invalid_argument for no series, a time limit that is not positive, or a page that
  // leaves no room for the plots.
  BenchFigure(std::vector<BenchSeries> series, double time_limit,
              const BenchFigureOptions& options);

  void draw(Canvas& canvas) const;
  PageSize page() const { return options_.page; }

  // The subtitle's lines: what the bands and crosses are, then who has too few runs for them.
  std::vector<std::string> subtitle() const;
  // Whether series s has its cost band (enough runs for the interval).
  bool hasBand(std::size_t s) const { return banded_.at(s); }

  // Where things are, in px: for tests.
  const Rect& successPlot() const { return success_plot_; }
  const Rect& costPlot() const { return cost_plot_; }
  Vec2 successPixel(double time, double share) const;
  Vec2 costPixel(double time, double cost) const;
  double timeAxisStart() const { return t_lo_; }
  double timeAxisEnd() const { return t_hi_; }
  // When series s's first and last runs stopped (at most the axis's end): its curves are solid
  // to the first, dashed to the last, and stop there.
  double firstEnd(std::size_t s) const { return first_end_.at(s); }
  double lastEnd(std::size_t s) const { return last_end_.at(s); }
  static Rgba colourOf(std::size_t series);

 private:
  double timeX(double t) const;
  double costY(double c) const;
  void drawTimeAxis(Canvas& canvas, const Rect& plot, bool labels) const;
  // The time axis's labels, (time, text): the axis's end, then the decades whose label keeps
  // clear of those already taken.
  std::vector<std::pair<double, std::string>> timeLabels() const;
  // A curve's staircase, solid up to series s's first run's end and dashed after it.
  void drawCurve(Canvas& canvas, const std::vector<Vec2>& line, std::size_t s) const;
  void drawSuccess(Canvas& canvas) const;
  void drawCost(Canvas& canvas) const;
  void drawLegend(Canvas& canvas) const;
  // Ends a panel begun with beginGroup and pushClip: its frame and its y axis's title.
  void closePanel(Canvas& canvas, const Rect& plot, const char* y_title) const;
  std::string legendLabel(std::size_t series) const;
  int flowLegend(double left, double width);  // places legend_items_; returns the rows

  std::vector<BenchSeries> series_;
  std::vector<std::vector<bench::CurvePoint>> curves_;  // per series
  std::vector<bench::MedianEstimate> t_init_, c_init_;  // per series, over its solved runs
  std::vector<std::size_t> solved_;                     // per series, by the time limit
  std::vector<double> first_end_, last_end_;            // per series
  // Per series: whether its runs (bands) and its solved runs (arms) are enough for an interval
  // at the confidence; and the fewest runs that are.
  std::vector<bool> banded_, armed_;
  std::size_t min_runs_ = 0;
  double time_limit_;
  BenchFigureOptions options_;
  double font_ = 12;
  double t_lo_ = 1e-3, t_hi_ = 1;
  double c_lo_ = 0, c_hi_ = 1;
  Rect success_plot_, cost_plot_, legend_;
  std::vector<Vec2> legend_items_;  // per series: x in px, and the row
};

// By the file's extension: .png (at `dpi`), .svg or .pdf; std::invalid_argument for another.
void writeBenchFigure(const BenchFigure& figure, const std::string& path, double dpi = 96);

}  // namespace fdit::viz
