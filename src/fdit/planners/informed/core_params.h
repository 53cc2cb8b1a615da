#pragma once

#include <cstdint>
#include <limits>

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
  // [nn_index] the nearest-neighbour structure: auto (k-d tree up to R^12, else a scan),
  // kdtree, scan, or gnat (OMPL's, as OMPL's EIT* uses; for comparisons).
  nn::Structure nn_index = nn::Structure::kAuto;
};

// [ellipse] axis: Definition 1's axis-aligned scales | oriented: a spheroid along the force.
enum class EllipseModel : std::uint8_t { kAxis, kOriented };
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
// [stop_rule] threshold: refine while Phi >= phi_max | rise: also stop when Phi rises.
enum class StopRule : std::uint8_t { kThreshold, kRise };

// How a vertex's neighbours are found. `knn` is EIT*'s plain (Euclidean) neighbour set;
// `elliptical` is FDIT*'s force-directed search over valid and invalid samples
// (docs/design.md, "How the project reads the paper").
struct NeighbourParams {
  bool elliptical = false;  // [neighbours] knn | elliptical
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
  double falloff = -1;             // [falloff] p in 1/r^p; -1: n - 1 (Coulomb in R^n)
  bool goal_pull = false;          // [goal_pull] add a unit pull toward the goal
  bool normalise = false;          // [normalise] unit-length resultant
  bool widen_final_query = false;  // [widen_final_query] final query with k^(log2 n) samples,
                                   // intersected with the plain k-NN of valid samples
};

// [variant] which reading of FDIT* the switches above start from.
enum class Variant : std::uint8_t { kPaper, kReference };

}  // namespace fdit::planners
