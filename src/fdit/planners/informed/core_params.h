#pragma once

#include <cstdint>
#include <limits>

#include "fdit/force/coulomb.h"
#include "fdit/force/rgg_parameters.h"
#include "fdit/nn/point_index.h"

namespace fdit::planners {

// The EIT* core's settings (OMPL ParamSet names in brackets). Defaults are the paper's.
struct CoreParams {
  std::uint32_t batch_size = 200;           // [samples_per_batch] valid samples a batch
  double rewire_factor = 1.001;             // [rewire_factor] eta in k(q) and r(q)
  bool use_k_nearest = true;                // [use_k_nearest] else r-nearest
  bool pruning = true;                      // [use_graph_pruning]
  std::uint32_t initial_sparse_checks = 1;  // [initial_sparse_checks] reverse-search states an edge
  // [suboptimality_factor] the forward search's effort-first inflation before the first
  // solution; it drops to 1 once a solution exists (EIT*'s rule). Infinity: effort first.
  double suboptimality_factor = std::numeric_limits<double>::infinity();
  std::uint32_t max_batches = 0;  // [max_batches] 0: no limit; else stop before batch N + 1
  // [nn_index] the nearest-neighbour structure: auto (the k-d tree, its nodes pruning a search
  // where that pays; nn/point_index.h), kdtree, scan, or gnat (OMPL's, as OMPL's EIT* uses;
  // for comparisons).
  nn::Structure nn_index = nn::Structure::kAuto;
  // [k_constant] k_rgg in k(q) = ceil(eta k_rgg log q): paper: e (1 + 1/n) | ompl: floor(e +
  // e/n), the integer OMPL's EIT* and the authors' code store it in.
  force::NearestCountConstant k_constant = force::NearestCountConstant::kPaper;
  // [reverse_when_forward_empty] the reverse search goes on when the forward queue is empty
  // (OMPL >= 2.0's EIT*) | 0: it stops then too (the authors' 1.5.2-era tree).
  bool reverse_when_forward_empty = true;
};

// [ellipse] axis: Definition 1's axis-aligned scales | oriented: a spheroid along the force |
// arm: the planar arm's distance with link i weighted 1 / |F_i| (the authors' code: no floor,
// no volume normalisation).
enum class EllipseModel : std::uint8_t { kAxis, kOriented, kArm };
// [metric] the distance of the ball and of the force's falloff: euclidean | planar_arm (the
// coordinates read as the joint angles of a planar arm with unit links, as the authors' code
// does on every problem). Plain k-NN and r-disc queries stay Euclidean.
enum class BaseMetric : std::uint8_t { kEuclidean, kPlanarArm };
// [stretch] along: long where the force is strong (the paper) | across: the reciprocal shape,
// short along the force (an ablation: near a wall the force is the wall's push, so `along`
// reaches into the wall and `across` runs beside it).
enum class Stretch : std::uint8_t { kAlong, kAcross };
// [keep] which step's charge set is kept: last (the paper) | best (lowest Phi).
enum class KeepRule : std::uint8_t { kLast, kBest };
// [neighbour_set] which samples become neighbours once the metric is chosen: charges, the
// valid members of the kept charge set (docs/design.md, reading 4) | valid_k, the k nearest
// valid samples under the kept metric (Alg. 3's output read literally: as many as EIT* gets).
enum class NeighbourSet : std::uint8_t { kCharges, kValidK };
// [phi_definition] share: invalid/k | ratio: invalid/valid (the authors' code).
enum class PhiDefinition : std::uint8_t { kShare, kRatio };
// [stop_rule] threshold: refine while Phi >= phi_max | rise: also stop when Phi rises, keeping
// the set before the rise | authors: a rise at the first refinement returns the plain
// Euclidean k-NN; a later rise stops and keeps the risen step (the authors' code).
enum class StopRule : std::uint8_t { kThreshold, kRise, kAuthors };
// [elliptical_k] rule: the elliptical search counts by the neighbourhood rule (k, or every
// sample within r(q) when use_k_nearest=0) | always: by k(q) even with r-nearest neighbours.
enum class EllipticalCount : std::uint8_t { kRule, kAlways };
// [neighbour_cache] with reverse_elliptical=0: per_search, each search its own list (a vertex
// can be queried twice a batch) | shared: one list, filled by whichever search asks first.
enum class NeighbourCache : std::uint8_t { kPerSearch, kShared };
// [charge_count] k_total: the k nearest samples of either kind | k_valid: nearest first until
// k valid ones are in, the invalid ones met on the way with them.
enum class ChargeCount : std::uint8_t { kTotal, kValid };
// [charge_pool] graph: the samples alive in the graph (starts and goals included; invalid ones
// pruned like valid ones) | all_drawn: every sample ever drawn, valid or not, never pruned,
// without the starts and goals.
enum class ChargePool : std::uint8_t { kGraph, kAllDrawn };

// [neighbours] How a vertex's neighbours are found: knn, EIT*'s plain (Euclidean) neighbour
// set (the planner `eit`) | elliptical, FDIT*'s force-directed search over valid and invalid
// samples (`fdit`; docs/design.md, "How the project reads the paper").
enum class NeighbourSearch : std::uint8_t { kKnn, kElliptical };

struct NeighbourParams {
  NeighbourSearch search = NeighbourSearch::kKnn;  // [neighbours]
  // [invalid_charges] keep in-collision samples as negative charges (FDIT*); when off the
  // charge set holds only valid samples and Phi is always 0.
  bool invalid_charges = true;
  bool force = true;  // [force] off: every step uses the ball (v = 1)
  EllipseModel ellipse = EllipseModel::kAxis;
  Stretch stretch = Stretch::kAlong;
  double v_min = 0.1;           // [v_min] floor of the axis scales before volume normalisation
  double phi_max = 0.1;         // [phi_max] refine while Phi >= phi_max
  std::uint32_t max_steps = 8;  // [max_steps] refinement steps after the initial ball
  KeepRule keep = KeepRule::kLast;
  bool reverse_elliptical = true;  // [reverse_elliptical] the reverse search uses it too
  NeighbourSet neighbour_set = NeighbourSet::kCharges;
  // The authors' public implementation, as parameters of the same loop ([variant] sets all):
  PhiDefinition phi_definition = PhiDefinition::kShare;
  StopRule stop_rule = StopRule::kThreshold;
  double falloff = -1;     // [falloff] p in 1/r^p; -1: n - 1 (Coulomb in R^n)
  bool goal_pull = false;  // [goal_pull] add a unit pull toward the goal
  // [normalise] off | after_pull: unit-length resultant (after the goal pull) | before_pull:
  // the charges' sum to unit length, the unit pull added, unit length again (the authors').
  force::Normalisation normalise = force::Normalisation::kOff;
  bool widen_final_query = false;  // [widen_final_query] final query with k^(log2 n) samples,
                                   // intersected with the plain k-NN of valid samples
  BaseMetric metric = BaseMetric::kEuclidean;
  EllipticalCount elliptical_k = EllipticalCount::kRule;
  NeighbourCache neighbour_cache = NeighbourCache::kPerSearch;
  ChargeCount charge_count = ChargeCount::kTotal;
  ChargePool charge_pool = ChargePool::kGraph;
  // [k_includes_self] plain Euclidean k-NN queries count the vertex itself among their k, so
  // return k - 1 others (OMPL's GNAT holds the vertex). Charge sets are not affected.
  bool k_includes_self = false;
  // [trace_forces] traces carry the force also where the search uses none (EIT*'s plain
  // queries, force=0): the force FDIT* would have felt there. Off, such records have no
  // force and no run computes one it does not use.
  bool trace_forces = false;
};

// [variant] which reading of FDIT* the switches above start from.
enum class Variant : std::uint8_t { kPaper, kReference };

// Everything the planner is set to, typed: what its parameter rows read and write
// (parameter_table.h) and what C++ callers get and set (ForceInformedTrees::settings()).
struct Settings {
  CoreParams core;
  NeighbourParams neighbours;
  Variant variant = Variant::kPaper;
};

}  // namespace fdit::planners
