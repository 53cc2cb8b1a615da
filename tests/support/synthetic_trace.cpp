#include "support/synthetic_trace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "fdit/common/rng.h"

namespace fdit::trace {
namespace {

class SyntheticRun {
 public:
  SyntheticRun(const SyntheticRunSpec& spec, PlannerObserver& obs)
      : spec_(spec), obs_(obs), rng_(spec.seed) {}

  void run() {
    for (std::uint32_t b = 0; b < spec_.batches; ++b) {
      batch(b);
      for (std::uint32_t q = 0; q < spec_.queries_per_batch; ++q) query(b);
      if (b >= 1) solution(b);
    }
    EndEvent e;
    e.iteration = iteration_;
    e.batch = spec_.batches ? spec_.batches - 1 : 0;
    e.reason = "batch limit";
    e.wall_time = 0.01 * spec_.batches;
    e.samples = next_id_;
    e.invalid_samples = invalid_;
    e.queries = query_;
    e.refinement_steps = steps_;
    e.state_checks = next_id_;
    e.edge_checks = 3 * query_;
    e.best_cost = best_;
    obs_.onEnd(e);
  }

 private:
  double coordinate() { return rng_.uniform01(); }
  std::size_t pick(std::size_t n) { return static_cast<std::size_t>(rng_.next() % n); }
  std::vector<double> randomVector(double lo, double hi) {
    std::vector<double> v(spec_.dimension);
    for (auto& x : v) x = rng_.uniform(lo, hi);
    return v;
  }

  void batch(std::uint32_t b) {
    BatchEvent e;
    e.iteration = iteration_;
    e.batch = b;
    e.informed_measure = 1.0 / (1 + b);
    e.best_cost = best_;
    e.k = spec_.charges;
    e.wall_time = 0.01 * b;
    // Prune some samples outside the tree (never the start or goal).
    if (b > 0) {
      std::vector<SampleId> keep;
      for (SampleId id : alive_) {
        if (id > 1 && !in_tree_.count(id) && rng_.uniform01() < 0.05) {
          e.pruned.push_back(id);
        } else {
          keep.push_back(id);
        }
      }
      alive_.swap(keep);
    }
    const std::uint32_t n = spec_.samples_per_batch + (b == 0 ? 2 : 0);
    for (std::uint32_t i = 0; i < n; ++i) {
      Sample s;
      s.id = next_id_++;
      s.x = randomVector(0, 1);
      // Samples 0 and 1 are the scene's start and goal (syntheticHeader), as a reader checks.
      if (s.id <= 1) s.x.assign(spec_.dimension, s.id == 0 ? 0.1 : 0.9);
      s.valid = s.id <= 1 || rng_.uniform01() >= spec_.invalid_fraction;
      invalid_ += s.valid ? 0 : 1;
      valid_[s.id] = s.valid;
      alive_.push_back(s.id);
      e.added.push_back(std::move(s));
    }
    obs_.onBatch(e);
    if (b == 0) {
      in_tree_.insert(0);
      tree_members_.push_back(0);
    }
  }

  SampleId randomValidAlive() {
    for (;;) {
      const SampleId id = alive_[pick(alive_.size())];
      if (valid_[id]) return id;
    }
  }

  void query(std::uint32_t b) {
    QueryEvent q;
    q.iteration = ++iteration_;
    q.batch = b;
    q.query = query_++;
    q.vertex = randomValidAlive();
    q.centre = randomVector(0, 1);
    q.k = spec_.charges;
    q.elliptical = true;
    const bool charges = obs_.wantsCharges();
    for (std::uint32_t s = 0; s < spec_.steps; ++s) {
      RefinementStep st;
      st.step = s;
      st.direction = s == 0 ? std::vector<double>(spec_.dimension, 1.0) : randomVector(-1, 1);
      st.ellipsoid.v = randomVector(0.1, 2);
      st.ellipsoid.radius = rng_.uniform(0.05, 0.5);
      st.resultant = randomVector(-1, 1);
      for (std::uint32_t c = 0; c < spec_.charges; ++c) {
        const SampleId id = alive_[pick(alive_.size())];
        (valid_[id] ? st.positives : st.negatives) += 1;
        if (!charges) continue;
        Charge ch;
        ch.id = id;
        ch.sign = valid_[id] ? 1 : -1;
        ch.distance = rng_.uniform(0.01, 0.5);
        ch.metric_distance = ch.distance * rng_.uniform(0.5, 2);
        ch.force = randomVector(-1, 1);
        st.charges.push_back(std::move(ch));
      }
      st.phi = static_cast<double>(st.negatives) / spec_.charges;
      q.steps.push_back(std::move(st));
    }
    steps_ += spec_.steps;
    q.chosen_step = spec_.steps ? spec_.steps - 1 : 0;
    for (std::uint32_t c = 0; c < spec_.charges / 2; ++c)
      q.neighbours.push_back(randomValidAlive());
    obs_.onQuery(q);
    tree(b, q.vertex);
  }

  void tree(std::uint32_t b, SampleId vertex) {
    TreeEvent t;
    t.iteration = iteration_;
    t.batch = b;
    t.parent = tree_members_[pick(tree_members_.size())];
    t.child = vertex;
    t.edge_cost = rng_.uniform(0.01, 0.3);
    t.cost_to_come = t.edge_cost + rng_.uniform(0, 2);
    if (vertex == 0 || t.parent == vertex) return;
    if (!in_tree_.count(vertex)) {
      t.kind = TreeEvent::Kind::kAdd;
      in_tree_.insert(vertex);
      tree_members_.push_back(vertex);
      parent_[vertex] = t.parent;
    } else if (rng_.uniform01() < 0.5) {
      t.kind = TreeEvent::Kind::kRewire;
      t.old_parent = parent_[vertex];
      parent_[vertex] = t.parent;
    } else {
      t.kind = TreeEvent::Kind::kInvalidEdge;
    }
    obs_.onTree(t);
  }

  void solution(std::uint32_t b) {
    SolutionEvent s;
    s.iteration = iteration_;
    s.batch = b;
    s.wall_time = 0.01 * b + 0.005;
    s.first = !std::isfinite(best_);
    best_ = std::isfinite(best_) ? best_ * 0.9 : 3.0;
    s.cost = best_;
    s.path = {0};
    for (int i = 0; i < 3; ++i) s.path.push_back(randomValidAlive());
    s.path.push_back(1);
    obs_.onSolution(s);
  }

  const SyntheticRunSpec& spec_;
  PlannerObserver& obs_;
  StableRng rng_;
  std::vector<SampleId> alive_;
  std::unordered_map<SampleId, bool> valid_;
  std::unordered_set<SampleId> in_tree_;
  std::vector<SampleId> tree_members_;
  std::unordered_map<SampleId, SampleId> parent_;
  SampleId next_id_ = 0;
  std::uint64_t iteration_ = 0, query_ = 0, steps_ = 0, invalid_ = 0;
  double best_ = std::numeric_limits<double>::infinity();
};

}  // namespace

Header syntheticHeader(const SyntheticRunSpec& spec) {
  Header h;
  h.tool_version = FDIT_VERSION;
  h.planner = "synthetic";
  h.parameters = {{"charges", std::to_string(spec.charges)}, {"steps", std::to_string(spec.steps)}};
  h.seed = static_cast<std::uint32_t>(spec.seed);
  h.dimension = spec.dimension;
  h.lower.assign(spec.dimension, 0.0);
  h.upper.assign(spec.dimension, 1.0);
  h.batch_limit = spec.batches;
  // A scene of the run's dimension (the reader checks that it reads back): the unit cube.
  std::string start, goal;
  for (std::size_t i = 0; i < spec.dimension; ++i) {
    start += (i ? ", " : "") + std::string("0.1");
    goal += (i ? ", " : "") + std::string("0.9");
  }
  h.scene_yaml = "name: synthetic\ndimension: " + std::to_string(spec.dimension) +
                 "\nbounds: [0, 1]\nstart: [" + start + "]\ngoal: {state: [" + goal + "]}\n";
  return h;
}

void emitSyntheticRun(const SyntheticRunSpec& spec, PlannerObserver& observer) {
  SyntheticRun(spec, observer).run();
}

}  // namespace fdit::trace
