#include "fdit/planners/parameter_table.h"

#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <utility>

#include "fdit/common/value_text.h"

namespace fdit::planners {
namespace {

// Upper limits that keep one run's memory and time bounded; the paper's values are far below.
constexpr std::uint64_t kMaxBatchSize = 1'000'000;
constexpr std::uint64_t kMaxSparseChecks = 1'000'000;
constexpr std::uint64_t kMaxRefinementSteps = 100;

ParameterRow flag(const char* name, bool& field, const char* description) {
  return {name,
          ParameterType::kFlag,
          "0,1",
          "0 or 1",
          field ? "1" : "0",
          description,
          [name, &field](const std::string& t) { field = readFlag(name, t); },
          [&field] { return std::string(field ? "1" : "0"); }};
}

template <class T>
ParameterRow count(const char* name, T& field, std::uint64_t min, std::uint64_t max,
                   const char* description) {
  return {name,
          ParameterType::kWhole,
          std::to_string(min) + ":1:" + std::to_string(max),
          "a whole number from " + std::to_string(min) + " to " + std::to_string(max),
          std::to_string(field),
          description,
          [name, &field, min, max](const std::string& t) {
            field = static_cast<T>(readCount(name, t, min, max));
          },
          [&field] { return std::to_string(field); }};
}

// `range` is OMPL's suggestion ("lo:step:hi"), `accepted` what is read exactly.
ParameterRow real(const char* name, double& field, RealRange accepted, const char* range,
                  const char* description) {
  return {name,
          ParameterType::kReal,
          range,
          accepted.describe(),
          formatReal(field),
          description,
          [name, &field, accepted](const std::string& t) { field = readReal(name, t, accepted); },
          [&field] { return formatReal(field); }};
}

// `aliases` are read too but never written back, nor offered as the range.
template <class E>
ParameterRow choice(const char* name, E& field,
                    std::initializer_list<std::pair<const char*, E>> words, const char* description,
                    std::initializer_list<std::pair<const char*, E>> aliases = {}) {
  std::vector<std::pair<const char*, E>> list(words);
  std::string range, accepts;
  for (const auto& w : list) {
    range += (range.empty() ? "" : ",") + std::string(w.first);
    accepts += (accepts.empty() ? "one of " : ", ") + std::string(w.first);
  }
  std::vector<std::pair<const char*, E>> alias_list(aliases);
  auto get = [&field, list] {
    for (const auto& [word, value] : list) {
      if (value == field) return std::string(word);
    }
    return std::string();
  };
  return {name,
          ParameterType::kChoice,
          range,
          accepts,
          get(),
          description,
          [name, &field, list, alias_list](const std::string& t) {
            for (const auto& [word, value] : alias_list) {
              if (t == word) {
                field = value;
                return;
              }
            }
            field = readChoice(name, t, list);
          },
          get};
}

}  // namespace

const char* typeName(ParameterType type) {
  switch (type) {
    case ParameterType::kFlag:
      return "bool";
    case ParameterType::kWhole:
      return "int";
    case ParameterType::kReal:
      return "double";
    case ParameterType::kChoice:
      return "enum";
  }
  return "?";
}

void setVariant(Variant variant, CoreParams& c, NeighbourParams& n) {
  // The paper's reading is the defaults; the authors' public implementation, point by point
  // (docs/design.md, "The authors' code"), is the other value of every row below.
  const bool ref = variant == Variant::kReference;
  const CoreParams pc;
  const NeighbourParams pn;
  auto pick = [ref](auto& field, auto paper, auto reference) { field = ref ? reference : paper; };
  // The graph: r-disc neighbours, OMPL's integer k constant (k still drives the force code),
  // k-NN queries that count the vertex, and the reverse search stops with the forward queue.
  pick(c.use_k_nearest, pc.use_k_nearest, false);
  pick(c.k_constant, pc.k_constant, force::NearestCountConstant::kOmplInteger);
  pick(c.reverse_when_forward_empty, pc.reverse_when_forward_empty, false);
  pick(n.k_includes_self, pn.k_includes_self, true);
  pick(n.elliptical_k, pn.elliptical_k, EllipticalCount::kAlways);
  // Where the force code runs: forward expansions only, into the one cache both searches share.
  pick(n.reverse_elliptical, pn.reverse_elliptical, false);
  pick(n.neighbour_cache, pn.neighbour_cache, NeighbourCache::kShared);
  // Charges: every drawn sample, counted until k valid ones are in.
  pick(n.invalid_charges, pn.invalid_charges, true);
  pick(n.charge_pool, pn.charge_pool, ChargePool::kAllDrawn);
  pick(n.charge_count, pn.charge_count, ChargeCount::kValid);
  // The loop: Phi as invalid/valid, no threshold, their stop rule, three passes at most.
  pick(n.phi_definition, pn.phi_definition, PhiDefinition::kRatio);
  pick(n.phi_max, pn.phi_max, 0.0);
  pick(n.stop_rule, pn.stop_rule, StopRule::kAuthors);
  pick(n.max_steps, pn.max_steps, std::uint32_t{3});
  pick(n.keep, pn.keep, KeepRule::kLast);
  pick(n.force, pn.force, true);
  // The force and the shape: 1/r in the planar arm's distance, normalised, a unit goal pull,
  // normalised again; the arm's distance with links weighted by that direction.
  pick(n.metric, pn.metric, BaseMetric::kPlanarArm);
  pick(n.falloff, pn.falloff, 1.0);
  pick(n.goal_pull, pn.goal_pull, true);
  pick(n.normalise, pn.normalise, force::Normalisation::kBeforePull);
  pick(n.ellipse, pn.ellipse, EllipseModel::kArm);
  pick(n.stretch, pn.stretch, Stretch::kAlong);
  // The result: a widened query under the last metric, cut down to the plain k-NN.
  pick(n.widen_final_query, pn.widen_final_query, true);
  pick(n.neighbour_set, pn.neighbour_set, NeighbourSet::kCharges);
}

std::vector<ParameterRow> parameterTable(Settings& s) {
  CoreParams& c = s.core;
  NeighbourParams& n = s.neighbours;
  using force::NearestCountConstant;
  using force::Normalisation;
  std::vector<ParameterRow> rows{
      count("samples_per_batch", c.batch_size, 1, kMaxBatchSize, "valid samples a batch"),
      real("rewire_factor", c.rewire_factor, RealRange::above(0), "0.:0.1:inf",
           "eta in k(q) and r(q)"),
      flag("use_k_nearest", c.use_k_nearest, "k-nearest (1) or r-nearest (0) neighbourhoods"),
      flag("use_graph_pruning", c.pruning,
           "prune samples, valid and invalid, that cannot improve the solution"),
      count("initial_sparse_checks", c.initial_sparse_checks, 1, kMaxSparseChecks,
            "states of an edge the reverse search checks at first (EIT*'s sparse checking)"),
      real("suboptimality_factor", c.suboptimality_factor, RealRange::atLeast(1).orInfinity(),
           "1.:0.1:inf", "EIT*'s effort-first inflation until the first solution, then 1"),
      count("max_batches", c.max_batches, 0, std::numeric_limits<std::uint32_t>::max(),
            "stop before batch N + 1 (--batches); 0: no limit"),
      choice("nn_index", c.nn_index,
             {{"auto", nn::Structure::kAuto},
              {"kdtree", nn::Structure::kKdTree},
              {"scan", nn::Structure::kScan},
              {"gnat", nn::Structure::kGnat}},
             "the nearest-neighbour structure: auto (the k-d tree, its nodes pruning a search "
             "where that pays), kdtree, scan, gnat (OMPL's)"),
      choice("neighbours", n.search,
             {{"knn", NeighbourSearch::kKnn}, {"elliptical", NeighbourSearch::kElliptical}},
             "FDIT*'s force-directed elliptical search or EIT*'s plain k-NN"),
      flag("invalid_charges", n.invalid_charges, "keep samples in collision as negative charges"),
      flag("force", n.force, "0: every step uses the ball"),
      choice("ellipse", n.ellipse,
             {{"axis", EllipseModel::kAxis},
              {"oriented", EllipseModel::kOriented},
              {"arm", EllipseModel::kArm}},
             "axis (Definition 1), oriented (a spheroid on F) or arm (the planar arm's "
             "distance, link i weighted 1 / |F_i|)"),
      choice("stretch", n.stretch, {{"along", Stretch::kAlong}, {"across", Stretch::kAcross}},
             "along: long where the force is strong; across: the reciprocal"),
      real("v_min", n.v_min, {0, 1, true, false}, "0.:0.01:1.",
           "floor of the axis scales, before volume normalisation"),
      real("phi_max", n.phi_max, RealRange::atLeast(0), "0.:0.01:inf",
           "refine while the invalid share Phi >= phi_max"),
      count("max_steps", n.max_steps, 0, kMaxRefinementSteps, "cap on refinements after the ball"),
      choice("keep", n.keep, {{"last", KeepRule::kLast}, {"best", KeepRule::kBest}},
             "the last step's charge set, or the best (lowest Phi)"),
      flag("reverse_elliptical", n.reverse_elliptical,
           "the reverse search uses the elliptical search too"),
      choice("neighbour_set", n.neighbour_set,
             {{"charges", NeighbourSet::kCharges}, {"valid_k", NeighbourSet::kValidK}},
             "charges: the valid members of the kept set; valid_k: the k nearest valid ones "
             "under its metric"),
      choice("phi_definition", n.phi_definition,
             {{"share", PhiDefinition::kShare}, {"ratio", PhiDefinition::kRatio}},
             "share: invalid/k; ratio: invalid/valid"),
      choice("stop_rule", n.stop_rule,
             {{"threshold", StopRule::kThreshold},
              {"rise", StopRule::kRise},
              {"authors", StopRule::kAuthors}},
             "threshold; rise: also stop when Phi rises, keeping the set before; authors: the "
             "authors' rule"),
      real("falloff", n.falloff, RealRange::atLeast(0).orValue(-1), "-1.:1.:inf",
           "p in 1/r^p; -1 means n - 1"),
      flag("goal_pull", n.goal_pull, "add a unit pull toward the goal"),
      // 0 and 1 are read as before normalise was a choice (traces and scripts keep working).
      choice("normalise", n.normalise,
             {{"off", Normalisation::kOff},
              {"after_pull", Normalisation::kAfterPull},
              {"before_pull", Normalisation::kBeforePull}},
             "scale the resultant to unit length: off, after_pull (pull included) or "
             "before_pull (the authors')",
             {{"0", Normalisation::kOff}, {"1", Normalisation::kAfterPull}}),
      flag("widen_final_query", n.widen_final_query,
           "final query for ceil(k^(log2 n)) samples under the kept metric, cut down to the "
           "plain k-NN"),
      choice("metric", n.metric,
             {{"euclidean", BaseMetric::kEuclidean}, {"planar_arm", BaseMetric::kPlanarArm}},
             "the ball's distance and the force's falloff: euclidean or planar_arm"),
      choice(
          "k_constant", c.k_constant,
          {{"paper", NearestCountConstant::kPaper}, {"ompl", NearestCountConstant::kOmplInteger}},
          "k_rgg in k(q): paper e(1 + 1/n), ompl floor(e + e/n)"),
      flag("k_includes_self", n.k_includes_self,
           "plain k-NN queries count the vertex among their k"),
      choice("elliptical_k", n.elliptical_k,
             {{"rule", EllipticalCount::kRule}, {"always", EllipticalCount::kAlways}},
             "rule: the elliptical search counts as the plain one; always: by k(q) also with "
             "r-nearest neighbours"),
      choice("neighbour_cache", n.neighbour_cache,
             {{"per_search", NeighbourCache::kPerSearch}, {"shared", NeighbourCache::kShared}},
             "with reverse_elliptical=0: a list a search, or one shared list"),
      choice("charge_count", n.charge_count,
             {{"k_total", ChargeCount::kTotal}, {"k_valid", ChargeCount::kValid}},
             "k_total: the k nearest of either kind; k_valid: nearest first until k valid ones "
             "are in"),
      choice("charge_pool", n.charge_pool,
             {{"graph", ChargePool::kGraph}, {"all_drawn", ChargePool::kAllDrawn}},
             "graph: the samples alive in the graph; all_drawn: every sample drawn, never "
             "pruned"),
      flag("reverse_when_forward_empty", c.reverse_when_forward_empty,
           "0: the reverse search also stops when the forward queue is empty"),
      flag("trace_forces", n.trace_forces,
           "traces carry the force FDIT* would feel also where the search uses none (eit, "
           "force=0)"),
  };
  ParameterRow v =
      choice("variant", s.variant, {{"paper", Variant::kPaper}, {"reference", Variant::kReference}},
             "reference sets every row the authors' code decides; paper sets each "
             "back");
  v.set = [set = v.set, &s](const std::string& t) {
    set(t);
    setVariant(s.variant, s.core, s.neighbours);
  };
  rows.push_back(std::move(v));
  return rows;
}

void checkSettings(const Settings& settings) {
  Settings copy = settings;
  for (const ParameterRow& row : parameterTable(copy)) {
    if (row.name == "variant") continue;  // setting it would set the rows it stands for
    const std::string text = row.get();
    if (text.empty()) throw std::invalid_argument(row.name + ": not one of its values");
    row.set(text);
  }
}

}  // namespace fdit::planners
