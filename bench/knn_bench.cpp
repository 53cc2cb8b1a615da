// Nearest-neighbour speed, measured in one run: fdit::nn::PointIndex (k-d tree and linear
// scan) against OMPL's GNAT and nanoflann, on uniform points in [0,1]^n. Prints time per
// query and the ratios the FDIT* index is judged by. Methods run round-robin over slices of
// the same queries and are timed by the thread's CPU clock, so other load on a shared machine
// (time this thread spends descheduled) does not count.
//
//   fdit_bench_knn [--quick] [--size N]... [--dim n]... [--queries Q] [--k K] [--refinement-only]
//
// Default: N = 1e4 and 1e5, n = 4, 8, 16, 2000 queries, k = 20. --quick: N = 2000, 20000 and
// 400 queries (a few seconds). --size / --dim replace the default lists.

#include <ompl/datastructures/NearestNeighborsGNAT.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <nanoflann.hpp>
#include <string>
#include <vector>

#include "fdit/common/rng.h"
#include "fdit/force/coulomb.h"
#include "fdit/force/search_shape.h"
#include "fdit/nn/point_index.h"
#include "fdit/nn/prefilter.h"

namespace {

using fdit::StableRng;
using fdit::nn::Id;
using fdit::nn::Metric;
using fdit::nn::Neighbour;
using fdit::nn::PointIndex;
using fdit::nn::Structure;
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Options {
  std::vector<std::size_t> sizes = {10000, 100000};
  std::vector<std::size_t> dimensions = {4, 8, 16};
  std::size_t queries = 2000;
  std::size_t k = 20;
  std::size_t rhythm_points = 20000;
  bool refinement_only = false;
};

struct Problem {
  std::size_t n = 0, count = 0;
  std::vector<double> points;   // count * n, row-major
  std::vector<double> queries;  // queries * n
  std::vector<double> scales;   // queries * n: v from a random force, v_min 0.1
  std::vector<double> axes;     // queries * n: spheroid direction
  std::vector<double> along, across;
  std::size_t queryCount() const { return queries.size() / n; }
  const double* query(std::size_t q) const { return queries.data() + q * n; }
};

Problem makeProblem(std::size_t n, std::size_t count, std::size_t queries, std::uint64_t seed) {
  StableRng rng(seed);
  Problem p;
  p.n = n;
  p.count = count;
  p.points.resize(count * n);
  for (double& x : p.points) x = rng.uniform01();
  p.queries.resize(queries * n);
  for (double& x : p.queries) x = rng.uniform01();
  std::vector<double> force(n), v(n), u(n);
  for (std::size_t q = 0; q < queries; ++q) {
    for (double& f : force) f = rng.uniform(-1, 1);
    fdit::force::axisScales(force.data(), n, 0.1, v.data());
    p.scales.insert(p.scales.end(), v.begin(), v.end());
    const fdit::force::Spheroid s =
        fdit::force::orientedSpheroid(force.data(), n, rng.uniform01(), 0.1, u.data());
    p.axes.insert(p.axes.end(), u.begin(), u.end());
    p.along.push_back(s.along);
    p.across.push_back(s.across);
  }
  return p;
}

// A method answers query q and returns a checksum of its answer (sum of ids), so methods can
// be checked to agree and the work cannot be optimised away.
struct Method {
  std::string name;
  std::function<std::uint64_t(std::size_t)> run;
  double median_seconds = 0;  // per query
  std::uint64_t checksum = 0;
  double perQueryMicros() const { return 1e6 * median_seconds; }
};

// Each method runs every query, in kRounds slices taken in turn; a method's time per query is
// the median over its slices, so a burst of load from elsewhere on the machine (which hits
// a slice or two) does not decide a ratio.
void runRoundRobin(std::vector<Method>& methods, std::size_t queries) {
  constexpr std::size_t kRounds = 9, kWarmUp = 50;
  std::vector<std::vector<double>> per_query(methods.size());
  for (std::size_t r = 0; r < kRounds; ++r) {
    const std::size_t begin = queries * r / kRounds, end = queries * (r + 1) / kRounds;
    for (std::size_t i = 0; i < methods.size(); ++i) {
      Method& m = methods[i];
      // Untimed warm-up on other queries: each method is timed with its own data in cache,
      // not with whatever the method before it left there.
      for (std::size_t w = 0; w < kWarmUp; ++w) m.checksum += m.run((end + w) % queries);
      const double start = threadSeconds();
      for (std::size_t q = begin; q < end; ++q) m.checksum += m.run(q);
      const double seconds = threadSeconds() - start;
      per_query[i].push_back(seconds / static_cast<double>(end - begin));
    }
  }
  for (std::size_t i = 0; i < methods.size(); ++i) {
    std::sort(per_query[i].begin(), per_query[i].end());
    methods[i].median_seconds = per_query[i][kRounds / 2];
  }
}

std::uint64_t idSum(const std::vector<Neighbour>& out) {
  std::uint64_t s = 0;
  for (const Neighbour& nb : out) s += nb.id;
  return s;
}

PointIndex makeIndex(const Problem& p, Structure structure) {
  PointIndex index(p.n, structure);
  std::vector<Id> ids(p.count);
  for (std::size_t i = 0; i < p.count; ++i) ids[i] = static_cast<Id>(i);
  index.add(ids.data(), p.points.data(), p.count);
  index.rebuild();
  return index;
}

// nanoflann's view of the points, and an axis-weighted distance for it. nanoflann binds the
// distance object at construction, so per-query weights have to come through a shared
// pointer that each query overwrites.
struct Cloud {
  const Problem* p;
  std::size_t kdtree_get_point_count() const { return p->count; }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return p->points[i * p->n + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

struct WeightedL2 {
  using ElementType = double;
  using DistanceType = double;
  const Cloud& cloud;
  const double* const* weights;
  WeightedL2(const Cloud& c, const double* const* w) : cloud(c), weights(w) {}
  double evalMetric(const double* a, std::uint32_t b, std::size_t size) const {
    double r = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const double d = (a[i] - cloud.kdtree_get_pt(b, i)) * (*weights)[i];
      r += d * d;
    }
    return r;
  }
  template <class U, class V>
  double accum_dist(U a, V b, std::size_t i) const {
    const double d = (a - b) * (*weights)[i];
    return d * d;
  }
};

using NanoEuclidean =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, -1,
                                        std::uint32_t>;
using NanoWeighted = nanoflann::KDTreeSingleIndexAdaptor<WeightedL2, Cloud, -1, std::uint32_t>;

void printHeader(const char* title, const char* columns) {
  std::printf("\n%s\n%s\n", title, columns);
}

const char* agree(const std::vector<Method>& methods, std::size_t a, std::size_t b) {
  return methods[a].checksum == methods[b].checksum ? "yes" : "NO";
}

void benchProblem(const Options& opt, const Problem& p, std::vector<std::string>& ellipse_rows,
                  std::vector<std::string>& euclid_rows, std::vector<std::string>& oriented_rows,
                  std::vector<std::string>& build_rows) {
  const std::size_t k = opt.k, queries = p.queryCount(), n = p.n;
  const double build_start = threadSeconds();
  PointIndex tree = makeIndex(p, Structure::kKdTree);
  const double build_ms = 1e3 * (threadSeconds() - build_start);
  PointIndex scan = makeIndex(p, Structure::kScan);
  // nn_index=auto is a k-d tree whose nodes prune only where that pays (point_index.h): not the
  // same searches as an explicit kKdTree, so it is measured on an index of its own.
  PointIndex automatic = makeIndex(p, Structure::kAuto);
  const Structure chosen = automatic.structure();
  std::vector<Neighbour> out;
  std::vector<Metric> weighted, oriented;
  for (std::size_t q = 0; q < queries; ++q) {
    weighted.push_back(Metric::axisWeighted(p.scales.data() + q * n, n));
    oriented.push_back(Metric::oriented(p.axes.data() + q * n, n, p.along[q], p.across[q]));
  }
  const Metric euclidean = Metric::euclidean(n);
  char row[512];

  {  // Rebuild cost: the price of the lazy rebuild after a batch of 200.
    PointIndex growing = makeIndex(p, Structure::kKdTree);
    StableRng rng(99);
    std::vector<double> batch(200 * n);
    for (double& x : batch) x = rng.uniform01();
    std::vector<Id> ids(200);
    for (std::size_t i = 0; i < 200; ++i) ids[i] = static_cast<Id>(p.count + i);
    growing.add(ids.data(), batch.data(), 200);
    const double start = threadSeconds();
    growing.nearest(p.query(0), k, euclidean, out);  // rebuilds first
    const double first_ms = 1e3 * (threadSeconds() - start);
    std::snprintf(row, sizeof row, "R^%-3zu %7zu  %9.2f  %22.2f", n, p.count, build_ms, first_ms);
    build_rows.push_back(row);
  }

  {  // Elliptical (axis-weighted) k-NN.
    std::vector<Method> m = {
        {"tree-ellipse",
         [&](std::size_t q) { return tree.nearest(p.query(q), k, weighted[q], out), idSum(out); }},
        {"scan-ellipse",
         [&](std::size_t q) { return scan.nearest(p.query(q), k, weighted[q], out), idSum(out); }},
        {"tree-euclid",
         [&](std::size_t q) { return tree.nearest(p.query(q), k, euclidean, out), idSum(out); }},
        {"scan-euclid",
         [&](std::size_t q) { return scan.nearest(p.query(q), k, euclidean, out), idSum(out); }},
        {"auto-ellipse",
         [&](std::size_t q) {
           return automatic.nearest(p.query(q), k, weighted[q], out), idSum(out);
         }},
        {"auto-euclid",
         [&](std::size_t q) {
           return automatic.nearest(p.query(q), k, euclidean, out), idSum(out);
         }},
    };
    runRoundRobin(m, queries);
    const double te = m[0].perQueryMicros(), se = m[1].perQueryMicros();
    const double tu = m[2].perQueryMicros();
    const double auto_e = m[4].perQueryMicros(), auto_u = m[5].perQueryMicros();
    std::snprintf(
        row, sizeof row, "R^%-3zu %7zu  %-7s  %9.1f %9.1f %9.1f  %9.2fx  %11.2fx  %14.2fx    %s", n,
        p.count, fdit::nn::structureName(chosen), te, se, tu, se / te, se / auto_e, auto_e / auto_u,
        std::string(agree(m, 0, 1)) == "yes" && std::string(agree(m, 0, 4)) == "yes" &&
                std::string(agree(m, 2, 5)) == "yes"
            ? "yes"
            : "NO");
    ellipse_rows.push_back(row);
  }

  {  // Oriented spheroid k-NN.
    std::vector<Method> m = {
        {"tree-oriented",
         [&](std::size_t q) { return tree.nearest(p.query(q), k, oriented[q], out), idSum(out); }},
        {"scan-oriented",
         [&](std::size_t q) { return scan.nearest(p.query(q), k, oriented[q], out), idSum(out); }},
    };
    runRoundRobin(m, queries);
    const double t = m[0].perQueryMicros(), s = m[1].perQueryMicros();
    std::snprintf(row, sizeof row, "R^%-3zu %7zu  %9.1f %9.1f  %9.2fx    %s", n, p.count, t, s,
                  s / t, agree(m, 0, 1));
    oriented_rows.push_back(row);
  }

  {                                    // Euclidean k-NN: ours against OMPL's GNAT and nanoflann.
    const std::size_t base = p.count;  // GNAT ids >= base name query points
    ompl::NearestNeighborsGNAT<std::uint32_t> gnat;
    gnat.setDistanceFunction([&p, base](const std::uint32_t& a, const std::uint32_t& b) {
      const double* x = a < base ? p.points.data() + a * p.n : p.queries.data() + (a - base) * p.n;
      const double* y = b < base ? p.points.data() + b * p.n : p.queries.data() + (b - base) * p.n;
      double s = 0;
      for (std::size_t i = 0; i < p.n; ++i) s += (x[i] - y[i]) * (x[i] - y[i]);
      return std::sqrt(s);
    });
    std::vector<std::uint32_t> all(p.count);
    for (std::size_t i = 0; i < p.count; ++i) all[i] = static_cast<std::uint32_t>(i);
    gnat.add(all);
    std::vector<std::uint32_t> gnat_out;

    Cloud cloud{&p};
    NanoEuclidean nano(n, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    nano.buildIndex();
    const double* weights = nullptr;
    NanoWeighted nano_w(n, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16), &weights);
    nano_w.buildIndex();
    std::vector<std::uint32_t> nano_ids(k);
    std::vector<double> nano_d(k), inverse(n);

    std::vector<Method> m = {
        {"ours",
         [&](std::size_t q) {
           return automatic.nearest(p.query(q), k, euclidean, out), idSum(out);
         }},
        {"gnat",
         [&](std::size_t q) {
           gnat.nearestK(static_cast<std::uint32_t>(base + q), k, gnat_out);
           std::uint64_t s = 0;
           for (std::uint32_t id : gnat_out) s += id;
           return s;
         }},
        {"scan",
         [&](std::size_t q) { return scan.nearest(p.query(q), k, euclidean, out), idSum(out); }},
        {"nanoflann",
         [&](std::size_t q) {
           const std::size_t found = nano.knnSearch(p.query(q), k, nano_ids.data(), nano_d.data());
           std::uint64_t s = 0;
           for (std::size_t i = 0; i < found; ++i) s += nano_ids[i];
           return s;
         }},
        {"nanoflann-ellipse",
         [&](std::size_t q) {
           for (std::size_t i = 0; i < n; ++i) inverse[i] = 1 / p.scales[q * n + i];
           weights = inverse.data();
           const std::size_t found =
               nano_w.knnSearch(p.query(q), k, nano_ids.data(), nano_d.data());
           std::uint64_t s = 0;
           for (std::size_t i = 0; i < found; ++i) s += nano_ids[i];
           return s;
         }},
        {"tree",
         [&](std::size_t q) { return tree.nearest(p.query(q), k, euclidean, out), idSum(out); }},
        {"tree-ellipse",
         [&](std::size_t q) { return tree.nearest(p.query(q), k, weighted[q], out), idSum(out); }},
    };
    runRoundRobin(m, queries);
    const double ours = m[0].perQueryMicros(), gn = m[1].perQueryMicros(),
                 sc = m[2].perQueryMicros(), na = m[3].perQueryMicros(), nw = m[4].perQueryMicros(),
                 tr = m[5].perQueryMicros(), tw = m[6].perQueryMicros();
    std::snprintf(row, sizeof row,
                  "R^%-3zu %7zu  %8.1f %8.1f %8.1f  %8.2fx %8.2fx   %9.1f %9.1f %8.1f %10.1f    "
                  "%s/%s/%s/%s",
                  n, p.count, ours, gn, sc, gn / ours, sc / ours, tr, na, tw, nw, agree(m, 0, 1),
                  agree(m, 0, 2), agree(m, 0, 3), agree(m, 4, 6));
    euclid_rows.push_back(row);
  }
}

// The planner's rhythm: a batch of 200 points, then `per_batch` elliptical k-NN queries at
// points of the set (the query point left out), repeated up to `final_count` points. Total
// CPU seconds for: the index's own rebuild policy, a rebuild after every batch, and the scan.
struct RhythmTimes {
  double lazy = 0, every_batch = 0, scan = 0;
};

RhythmTimes plannerRhythm(const Problem& p, std::size_t final_count, std::size_t per_batch,
                          std::size_t k) {
  const std::size_t n = p.n, batch = 200;
  RhythmTimes t;
  for (int mode = 0; mode < 3; ++mode) {
    PointIndex index(n, mode == 2 ? Structure::kScan : Structure::kKdTree);
    std::vector<Neighbour> out;
    std::vector<Id> ids(batch);
    StableRng rng(5);
    const double start = threadSeconds();
    for (std::size_t added = 0; added + batch <= final_count; added += batch) {
      for (std::size_t i = 0; i < batch; ++i) ids[i] = static_cast<Id>(added + i);
      index.add(ids.data(), p.points.data() + added * n, batch);
      if (mode == 1) index.rebuild();
      for (std::size_t q = 0; q < per_batch; ++q) {
        const std::size_t at = rng.next() % (added + batch);
        const std::size_t shape = rng.next() % p.queryCount();
        const Metric metric = Metric::axisWeighted(p.scales.data() + shape * n, n);
        index.nearest(p.points.data() + at * n, k, metric, out, static_cast<Id>(at));
      }
    }
    const double seconds = threadSeconds() - start;
    (mode == 0 ? t.lazy : mode == 1 ? t.every_batch : t.scan) = seconds;
  }
  return t;
}

// FDIT*'s refinement loop on one pool of uniform points (half of them "invalid", signs only):
// step 0 the Euclidean k nearest, then `steps` times the members' Coulomb force shapes an
// axis-weighted metric (Definition 1, v_min 0.1) and the k nearest under it become the new
// members. "unbounded" answers every step from scratch; "bounded" passes the k-th smallest
// distance among every earlier step's members as the bound (what NeighbourFinder does), which
// lets the index run its float pass first. Per step CPU microseconds, and whether both give
// the same members every step.
struct RefinementTimes {
  double unbounded = 0, bounded = 0;
  bool same = true;
};

RefinementTimes refinementSteps(const Problem& p, Structure structure, std::size_t k,
                                std::size_t steps) {
  const std::size_t n = p.n;
  PointIndex index = makeIndex(p, structure);
  std::vector<std::int8_t> signs(p.count);
  for (std::size_t i = 0; i < p.count; ++i) signs[i] = i % 2 ? -1 : 1;
  RefinementTimes t;
  std::vector<Neighbour> members, other;
  std::vector<double> positions, force(n), v(n), known;
  std::vector<std::int8_t> member_signs;
  std::vector<Id> seen;
  for (int bounded = 0; bounded < 2; ++bounded) {
    double seconds = 0;
    std::uint64_t searched = 0;
    for (std::size_t q = 0; q < p.queryCount(); ++q) {
      const double* x = p.query(q);
      index.nearest(x, k, Metric::euclidean(n), members);
      seen.clear();
      for (std::size_t s = 0; s < steps; ++s) {
        positions.clear();
        member_signs.clear();
        for (const Neighbour& m : members) {
          positions.insert(positions.end(), p.points.begin() + m.id * n,
                           p.points.begin() + (m.id + 1) * n);
          member_signs.push_back(signs[m.id]);
          seen.push_back(m.id);
        }
        const fdit::force::ChargeSet charges{n, members.size(), positions.data(),
                                             member_signs.data()};
        fdit::force::ForceOptions options;
        options.falloff = static_cast<double>(n) - 1;
        fdit::force::coulombForce(x, charges, options, force.data());
        fdit::force::axisScales(force.data(), n, 0.1, v.data());
        const Metric metric = Metric::axisWeighted(v.data(), n);
        double bound = PointIndex::kUnbounded;
        if (bounded) {
          std::sort(seen.begin(), seen.end());
          seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
          known.clear();
          for (Id id : seen) known.push_back(metric.squaredDistance(&p.points[id * n], x));
          std::nth_element(known.begin(), known.begin() + static_cast<std::ptrdiff_t>(k - 1),
                           known.end());
          bound = known[k - 1] * (1 + 8 * std::numeric_limits<double>::epsilon());
        }
        const double start = threadSeconds();
        index.nearest(x, k, metric, members, fdit::nn::kNoId, bound);
        seconds += threadSeconds() - start;
        ++searched;
        if (bounded) {
          index.nearest(x, k, metric, other);  // the unbounded answer, untimed
          for (std::size_t i = 0; i < members.size(); ++i) {
            t.same = t.same && other.size() == members.size() && other[i].id == members[i].id &&
                     other[i].squared_distance == members[i].squared_distance;
          }
        }
      }
    }
    (bounded ? t.bounded : t.unbounded) = 1e6 * seconds / static_cast<double>(searched);
  }
  return t;
}

Options parse(int argc, char** argv) {
  Options opt;
  bool sized = false, dimensioned = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      opt.sizes = {2000, 20000};
      opt.queries = 400;
      opt.rhythm_points = 4000;
    } else if (a == "--size" && i + 1 < argc) {
      if (!sized) opt.sizes.clear();
      sized = true;
      opt.sizes.push_back(std::strtoul(argv[++i], nullptr, 10));
    } else if (a == "--dim" && i + 1 < argc) {
      if (!dimensioned) opt.dimensions.clear();
      dimensioned = true;
      opt.dimensions.push_back(std::strtoul(argv[++i], nullptr, 10));
    } else if (a == "--queries" && i + 1 < argc) {
      opt.queries = std::strtoul(argv[++i], nullptr, 10);
    } else if (a == "--refinement-only") {
      opt.refinement_only = true;
    } else if (a == "--k" && i + 1 < argc) {
      opt.k = std::strtoul(argv[++i], nullptr, 10);
    } else {
      std::fprintf(stderr,
                   "usage: %s [--quick] [--size N]... [--dim n]... [--queries Q] [--k K] "
                   "[--refinement-only]\n",
                   argv[0]);
      std::exit(2);
    }
  }
  bool bad = opt.queries < 9 || opt.k < 1 || opt.sizes.empty() || opt.dimensions.empty();
  for (std::size_t n : opt.dimensions) bad = bad || n < 1 || n > fdit::nn::kMaxDimension;
  for (std::size_t count : opt.sizes) bad = bad || count < 1;
  if (bad) {
    std::fprintf(stderr, "need --queries >= 9, --k >= 1, sizes >= 1, dims in [1, %zu]\n",
                 fdit::nn::kMaxDimension);
    std::exit(2);
  }
  return opt;
}

}  // namespace

int main(int argc, char** argv) {
  const Options opt = parse(argc, argv);
  std::printf("fdit_bench_knn: uniform points in [0,1]^n, %zu uniform queries each, k = %zu\n",
              opt.queries, opt.k);
  std::printf(
      "times: median over 9 slices of CPU microseconds per query; ratios > 1: the first is "
      "faster\n");
  std::vector<std::string> ellipse, euclid, oriented, build;
  for (const std::size_t n : opt.dimensions) {
    if (opt.refinement_only) break;
    for (const std::size_t count : opt.sizes) {
      const Problem p = makeProblem(n, count, opt.queries, 1000 * n + count);
      benchProblem(opt, p, ellipse, euclid, oriented, build);
      std::fprintf(stderr, "done R^%zu N=%zu\n", n, count);
    }
  }
  if (!opt.refinement_only) {
    printHeader("Elliptical (axis-weighted, v from random forces, v_min 0.1) k-NN",
                "dim        N  auto       tree us   scan us  tree-E us  scan/tree  scan/auto  "
                "auto-ell/auto-E  "
                "tree=scan=auto");
    for (const auto& r : ellipse) std::printf("%s\n", r.c_str());
    printHeader(
        "Euclidean k-NN: ours (auto) vs OMPL GNAT vs linear scan; nanoflann for reference",
        "dim        N   ours us  gnat us  scan us  gnat/ours scan/ours     tree us  nano us "
        "tree-ell nano-ell us    agree gnat/scan/nano/ell");
    for (const auto& r : euclid) std::printf("%s\n", r.c_str());
    printHeader("Oriented spheroid k-NN (random force direction, coherence uniform in [0,1])",
                "dim        N    tree us   scan us  scan/tree    tree=scan");
    for (const auto& r : oriented) std::printf("%s\n", r.c_str());
    printHeader("Adding N points and building the k-d tree; then adding 200 and one query",
                "dim        N   build ms  add 200 + first query ms");
    for (const auto& r : build) std::printf("%s\n", r.c_str());
  }
  std::printf(
      "\nRefinement steps (k = %zu, 6 steps a query, %zu queries): us per step, unbounded vs "
      "bounded\nby the earlier steps' members (float pass: %s)\n",
      opt.k, std::min<std::size_t>(opt.queries, 400), fdit::nn::prefilterPassName());
  std::printf("dim        N  structure  unbounded us  bounded us  unbounded/bounded  same\n");
  for (const std::size_t n : opt.dimensions) {
    for (const std::size_t count : {std::size_t{1000}, std::size_t{2500}}) {
      const Problem p = makeProblem(n, count, std::min<std::size_t>(opt.queries, 400), 3 * n);
      for (const Structure structure : {Structure::kKdTree, Structure::kScan}) {
        const RefinementTimes t = refinementSteps(p, structure, opt.k, 6);
        std::printf("R^%-3zu %7zu  %-9s  %12.2f  %10.2f  %16.2fx  %s\n", n, count,
                    fdit::nn::structureName(structure), t.unbounded, t.bounded,
                    t.unbounded / t.bounded, t.same ? "yes" : "NO");
      }
    }
  }

  if (opt.refinement_only) return 0;
  std::printf(
      "\nPlanner rhythm: batches of 200 up to N = %zu, each followed by Q elliptical "
      "k-NN queries at\npoints of the set; total CPU ms for the whole run\n",
      opt.rhythm_points);
  std::printf("dim      Q   own policy  rebuild each batch      scan   each/own  scan/own\n");
  for (const std::size_t n : opt.dimensions) {
    if (PointIndex(n).structure() != Structure::kKdTree) continue;
    const Problem p = makeProblem(n, opt.rhythm_points, 200, 7 * n);
    for (const std::size_t per_batch : {100u, 1000u}) {
      const RhythmTimes t = plannerRhythm(p, opt.rhythm_points, per_batch, opt.k);
      std::printf("R^%-3zu %5zu  %11.1f  %18.1f  %8.1f  %8.2fx  %7.2fx\n", n, per_batch,
                  1e3 * t.lazy, 1e3 * t.every_batch, 1e3 * t.scan, t.every_batch / t.lazy,
                  t.scan / t.lazy);
    }
  }
  return 0;
}
