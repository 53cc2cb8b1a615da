#include "fdit/planners/parameter_table.h"

#include <initializer_list>
#include <utility>

#include "fdit/common/value_text.h"

namespace fdit::planners {
namespace {

// Upper limits that keep one run's memory and time bounded; the paper's values are far below.
constexpr std::uint64_t kMaxBatchSize = 1'000'000;
constexpr std::uint64_t kMaxSparseChecks = 1'000'000;
constexpr std::uint64_t kMaxRefinementSteps = 100;

ParameterRow flag(const char* name, bool& field) {
  return {name, "0,1", [name, &field](const std::string& t) { field = readFlag(name, t); },
          [&field] { return std::string(field ? "1" : "0"); }};
}

template <class T>
ParameterRow count(const char* name, T& field, std::uint64_t min, std::uint64_t max) {
  return {name, "a whole number from " + std::to_string(min) + " to " + std::to_string(max),
          [name, &field, min, max](const std::string& t) {
            field = static_cast<T>(readCount(name, t, min, max));
          },
          [&field] { return std::to_string(field); }};
}

ParameterRow real(const char* name, double& field, RealRange range) {
  return {name, range.describe(),
          [name, &field, range](const std::string& t) { field = readReal(name, t, range); },
          [&field] { return formatReal(field); }};
}

// `aliases` are read too but never written back, nor offered as the range.
template <class E>
ParameterRow choice(const char* name, E& field,
                    std::initializer_list<std::pair<const char*, E>> words,
                    std::initializer_list<std::pair<const char*, E>> aliases = {}) {
  std::vector<std::pair<const char*, E>> list(words);
  std::string allowed;
  for (const auto& w : list) allowed += (allowed.empty() ? "" : ",") + std::string(w.first);
  std::vector<std::pair<const char*, E>> alias_list(aliases);
  return {name, allowed,
          [name, &field, list, alias_list](const std::string& t) {
            for (const auto& [word, value] : alias_list) {
              if (t == word) {
                field = value;
                return;
              }
            }
            field = readChoice(name, t, list);
          },
          [&field, list] {
            for (const auto& [word, value] : list) {
              if (value == field) return std::string(word);
            }
            return std::string();
          }};
}

}  // namespace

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
  pick(c.k_constant, pc.k_constant, KConstant::kOmpl);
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
  pick(n.normalise, pn.normalise, Normalise::kBeforePull);
  pick(n.ellipse, pn.ellipse, EllipseModel::kArm);
  pick(n.stretch, pn.stretch, Stretch::kAlong);
  // The result: a widened query under the last metric, cut down to the plain k-NN.
  pick(n.widen_final_query, pn.widen_final_query, true);
  pick(n.neighbour_set, pn.neighbour_set, NeighbourSet::kCharges);
}

std::vector<ParameterRow> parameterTable(CoreParams& c, NeighbourParams& n, Variant& variant) {
  std::vector<ParameterRow> rows{
      count("samples_per_batch", c.batch_size, 1, kMaxBatchSize),
      real("rewire_factor", c.rewire_factor, RealRange::above(0)),
      flag("use_k_nearest", c.use_k_nearest),
      flag("use_graph_pruning", c.pruning),
      count("initial_sparse_checks", c.initial_sparse_checks, 1, kMaxSparseChecks),
      real("suboptimality_factor", c.suboptimality_factor, RealRange::atLeast(1).orInfinity()),
      count("max_batches", c.max_batches, 0, std::numeric_limits<std::uint32_t>::max()),
      choice("nn_index", c.nn_index,
             {{"auto", nn::Structure::kAuto},
              {"kdtree", nn::Structure::kKdTree},
              {"scan", nn::Structure::kScan},
              {"gnat", nn::Structure::kGnat}}),
      choice("neighbours", n.elliptical, {{"knn", false}, {"elliptical", true}}),
      flag("invalid_charges", n.invalid_charges),
      flag("force", n.force),
      choice("ellipse", n.ellipse,
             {{"axis", EllipseModel::kAxis},
              {"oriented", EllipseModel::kOriented},
              {"arm", EllipseModel::kArm}}),
      choice("stretch", n.stretch, {{"along", Stretch::kAlong}, {"across", Stretch::kAcross}}),
      real("v_min", n.v_min, {0, 1, true, false}),
      real("phi_max", n.phi_max, RealRange::atLeast(0)),
      count("max_steps", n.max_steps, 0, kMaxRefinementSteps),
      choice("keep", n.keep, {{"last", KeepRule::kLast}, {"best", KeepRule::kBest}}),
      flag("reverse_elliptical", n.reverse_elliptical),
      choice("neighbour_set", n.neighbour_set,
             {{"charges", NeighbourSet::kCharges}, {"valid_k", NeighbourSet::kValidK}}),
      choice("phi_definition", n.phi_definition,
             {{"share", PhiDefinition::kShare}, {"ratio", PhiDefinition::kRatio}}),
      choice("stop_rule", n.stop_rule,
             {{"threshold", StopRule::kThreshold},
              {"rise", StopRule::kRise},
              {"authors", StopRule::kAuthors}}),
      real("falloff", n.falloff, RealRange::atLeast(0).orValue(-1)),
      flag("goal_pull", n.goal_pull),
      // 0 and 1 are read as before normalise was a choice (traces and scripts keep working).
      choice("normalise", n.normalise,
             {{"off", Normalise::kOff},
              {"after_pull", Normalise::kAfterPull},
              {"before_pull", Normalise::kBeforePull}},
             {{"0", Normalise::kOff}, {"1", Normalise::kAfterPull}}),
      flag("widen_final_query", n.widen_final_query),
      choice("k_constant", c.k_constant,
             {{"paper", KConstant::kPaper}, {"ompl", KConstant::kOmpl}}),
      flag("k_includes_self", n.k_includes_self),
      choice("elliptical_k", n.elliptical_k,
             {{"rule", EllipticalCount::kRule}, {"always", EllipticalCount::kAlways}}),
      choice("neighbour_cache", n.neighbour_cache,
             {{"per_search", NeighbourCache::kPerSearch}, {"shared", NeighbourCache::kShared}}),
      choice("charge_count", n.charge_count,
             {{"k_total", ChargeCount::kTotal}, {"k_valid", ChargeCount::kValid}}),
      choice("charge_pool", n.charge_pool,
             {{"graph", ChargePool::kGraph}, {"all_drawn", ChargePool::kAllDrawn}}),
      choice("metric", n.metric,
             {{"euclidean", BaseMetric::kEuclidean}, {"planar_arm", BaseMetric::kPlanarArm}}),
      flag("reverse_when_forward_empty", c.reverse_when_forward_empty),
  };
  ParameterRow v =
      choice("variant", variant, {{"paper", Variant::kPaper}, {"reference", Variant::kReference}});
  v.set = [set = v.set, &variant, &c, &n](const std::string& t) {
    set(t);
    setVariant(variant, c, n);
  };
  rows.push_back(std::move(v));
  return rows;
}

}  // namespace fdit::planners
