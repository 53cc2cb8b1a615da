#include "fdit/scene/generators.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fdit/common/rng.h"

namespace fdit::scene {
namespace {

// A box over [0,1]^n constrained only along axes 0 and 1.
validity::Box planeBox(std::size_t n, double x0lo, double x0hi, double x1lo, double x1hi,
                       std::string label) {
  validity::Box b{std::vector<double>(n, 0.0), std::vector<double>(n, 1.0), std::move(label)};
  b.lower[0] = x0lo;
  b.upper[0] = x0hi;
  b.lower[1] = x1lo;
  b.upper[1] = x1hi;
  return b;
}

bool coversInPlane(const validity::Box& b, const std::vector<double>& p) {
  return p[0] >= b.lower[0] && p[0] <= b.upper[0] && p[1] >= b.lower[1] && p[1] <= b.upper[1];
}

}  // namespace

std::vector<validity::Box> dividingWalls(std::size_t dimension) {
  if (dimension < 2) throw std::invalid_argument("dividing_walls needs at least 2 dimensions");
  const double wall_centre[3] = {0.25, 0.5, 0.75};
  const double wall_thickness[3] = {0.05, 0.10, 0.05};
  const double gap_width[6] = {0.05, 0.03, 0.01, 0.01, 0.03, 0.05};
  std::vector<validity::Box> boxes;
  for (int w = 0; w < 3; ++w) {
    const double x0lo = wall_centre[w] - wall_thickness[w] / 2;
    const double x0hi = wall_centre[w] + wall_thickness[w] / 2;
    // The wall is the pieces of [0,1] along axis 1 between consecutive gaps.
    double from = 0.0;
    for (int g = 0; g <= 6; ++g) {
      const double to = g < 6 ? (g + 1) / 7.0 - gap_width[g] / 2 : 1.0;
      boxes.push_back(
          planeBox(dimension, x0lo, x0hi, from, to,
                   "wall " + std::to_string(w + 1) + " piece " + std::to_string(g + 1)));
      if (g < 6) from = (g + 1) / 7.0 + gap_width[g] / 2;
    }
  }
  return boxes;
}

std::vector<validity::Box> randomRectangles(const RandomRectanglesParams& p,
                                            const std::vector<double>& start,
                                            const std::vector<double>& goal) {
  if (p.dimension < 2) throw std::invalid_argument("random_rectangles needs at least 2 dimensions");
  StableRng rng(p.seed);
  // Both loops are bounded: sides that cover the start or the goal in nearly every draw, or
  // that close the plane in every instance, are refused rather than searched for ever. Each
  // connectivity check rasterises every box on a 500 x 500 grid, so large boxes cost most: the
  // cells rasterised are budgeted too (about a second; the shipped scenes' boxes use 1 %).
  constexpr int kMaxInstanceDraws = 100;
  constexpr double kCell = 0.002, kMaxRasterCells = 1e8;
  const long max_box_draws = 100L * p.count + 1000;
  double raster_cells = 0;
  for (int attempt = 0; attempt < kMaxInstanceDraws; ++attempt) {
    std::vector<validity::Box> boxes;
    long draws = 0;
    while (static_cast<int>(boxes.size()) < p.count) {
      if (++draws > max_box_draws) {
        throw std::runtime_error(
            "random_rectangles: boxes of these sides cover the start or the goal in nearly "
            "every draw (" +
            std::to_string(p.count) + " boxes not placed in " + std::to_string(max_box_draws) +
            " draws); use smaller sides or fewer boxes");
      }
      double lo[2], hi[2];
      for (int a = 0; a < 2; ++a) {
        const double side = rng.uniform(p.min_side, p.max_side);
        const double centre = rng.uniform01();
        lo[a] = std::max(0.0, centre - side / 2);
        hi[a] = std::min(1.0, centre + side / 2);
      }
      validity::Box b = planeBox(p.dimension, lo[0], hi[0], lo[1], hi[1],
                                 "rectangle " + std::to_string(boxes.size() + 1));
      if (coversInPlane(b, start) || coversInPlane(b, goal)) continue;
      boxes.push_back(std::move(b));
    }
    raster_cells += 1 / (kCell * kCell);
    for (const validity::Box& b : boxes) {
      raster_cells +=
          ((b.upper[0] - b.lower[0]) / kCell + 3) * ((b.upper[1] - b.lower[1]) / kCell + 3);
    }
    if (connectedInPlane(boxes, start, goal, kCell)) return boxes;
    if (raster_cells > kMaxRasterCells) {
      throw std::runtime_error(
          "random_rectangles: no instance with start and goal connected after " +
          std::to_string(attempt + 1) +
          " draws, and boxes this large make more draws slow; use smaller "
          "sides or fewer boxes");
    }
  }
  throw std::runtime_error("random_rectangles: no instance with start and goal connected after " +
                           std::to_string(kMaxInstanceDraws) + " draws");
}

std::vector<validity::Box> corridorWalls(const CorridorParams& p) {
  const double half = p.corridor_width / 2;
  return {planeBox(2, p.wall_lower, p.wall_upper, 0.0, p.corridor_centre - half, "lower wall"),
          planeBox(2, p.wall_lower, p.wall_upper, p.corridor_centre + half, 1.0, "upper wall")};
}

bool connectedInPlane(const std::vector<validity::Box>& boxes, const std::vector<double>& start,
                      const std::vector<double>& goal, double cell) {
  const int n = static_cast<int>(std::ceil(1.0 / cell));
  // The n x n cells with a blocked border all round, so the search tests no bounds: cell (i, j)
  // is at index(i, j), its neighbours one step or one row of `w` away.
  const int w = n + 2;
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(w) * w, 0);
  auto index = [w](int i, int j) { return static_cast<std::size_t>(j + 1) * w + (i + 1); };
  for (int k = 0; k < w; ++k) {
    blocked[k] = blocked[static_cast<std::size_t>(w - 1) * w + k] = 1;
    blocked[static_cast<std::size_t>(k) * w] = blocked[static_cast<std::size_t>(k) * w + w - 1] = 1;
  }
  // Cells [i*cell, (i+1)*cell] that touch the closed box: an interval of i and one of j, found
  // from a cell beyond each end inwards.
  auto touched = [n, cell](double lo, double hi, int& first, int& last) {
    first = std::max(0, static_cast<int>(std::floor(lo / cell)) - 1);
    last = std::min(n - 1, static_cast<int>(std::floor(hi / cell)) + 1);
    while (first <= last && !((first + 1) * cell >= lo && first * cell <= hi)) ++first;
    while (last >= first && !((last + 1) * cell >= lo && last * cell <= hi)) --last;
  };
  for (const validity::Box& b : boxes) {
    int i0, i1, j0, j1;
    touched(b.lower[0], b.upper[0], i0, i1);
    touched(b.lower[1], b.upper[1], j0, j1);
    if (i0 > i1) continue;
    for (int j = j0; j <= j1; ++j) {
      std::fill_n(blocked.begin() + static_cast<std::ptrdiff_t>(index(i0, j)), i1 - i0 + 1, 1);
    }
  }
  auto cellOf = [&](const std::vector<double>& p) {
    // Clamped as doubles: a start far outside the bounds (refused later, with its line) must
    // not overflow the cast on the way there.
    const double top = n - 1;
    const int i = static_cast<int>(std::clamp(p[0] / cell, 0.0, top));
    const int j = static_cast<int>(std::clamp(p[1] / cell, 0.0, top));
    return index(i, j);
  };
  const std::size_t from = cellOf(start), to = cellOf(goal);
  if (blocked[from] || blocked[to]) return false;
  // Breadth first over the free cells; a visited cell is marked blocked.
  std::vector<std::uint32_t> open;
  open.reserve(static_cast<std::size_t>(n) * n);
  open.push_back(static_cast<std::uint32_t>(from));
  blocked[from] = 2;
  const std::ptrdiff_t steps[4] = {1, -1, w, -w};
  for (std::size_t head = 0; head < open.size(); ++head) {
    const std::size_t c = open[head];
    if (c == to) return true;
    for (const std::ptrdiff_t d : steps) {
      const std::size_t next = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + d);
      if (blocked[next]) continue;
      blocked[next] = 2;
      open.push_back(static_cast<std::uint32_t>(next));
    }
  }
  return false;
}

}  // namespace fdit::scene
