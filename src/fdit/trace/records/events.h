#pragma once

// The records of schema fdit-trace/1 (docs/trace-format.md describes the encoding). The
// planner fills these and hands them to a PlannerObserver; the trace writer encodes them and
// the reader decodes into the very same types, so there is one definition of every field.
//
// Conventions: sample ids are unique within a run and never reused; id 0 is the start and
// ids 1.. the goal states (all in batch 0). Every field holding wall-clock time has "time" in
// its name, so two traces of one seed can be compared with those fields ignored.

#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace fdit::trace {

using SampleId = std::uint32_t;
constexpr SampleId kNoSample = std::numeric_limits<SampleId>::max();

struct Sample {
  SampleId id = kNoSample;
  std::vector<double> x;
  bool valid = true;
};

// Which run the records belong to: everything needed to redraw it without the planner.
struct Header {
  std::string schema = "fdit-trace/1";
  std::string tool_version;
  std::string git_commit;  // empty when unknown
  std::string scene_path;
  std::string scene_hash;  // content hash of the scene file
  std::string scene_yaml;  // the expanded scene (sceneToYaml), so the trace stands alone
  int scene_instance = 0;
  std::string planner;                                          // registry name, e.g. "fdit"
  std::vector<std::pair<std::string, std::string>> parameters;  // every ParamSet value
  std::uint32_t seed = 0;
  std::uint32_t dimension = 0;
  std::vector<double> lower, upper;
  std::string detail = "full";    // "full" or "summary" (no per-charge records)
  double time_limit = 0;          // seconds; the run's bound, not a measurement
  std::uint32_t batch_limit = 0;  // 0: none
  std::string start_time;         // ISO 8601 wall clock when the run began
};

// A new batch: samples added (valid and invalid) and the samples pruned before adding them.
struct BatchEvent {
  std::uint64_t iteration = 0;
  std::uint32_t batch = 0;
  double informed_measure = 0;  // Lebesgue measure of the sampled set (informed set once solved)
  double best_cost = std::numeric_limits<double>::infinity();
  std::uint32_t k = 0;  // neighbour count k(q) for this batch's queries (0 if r-nearest)
  double radius = 0;    // r(q) when the planner uses r-nearest neighbours, else 0
  std::vector<SampleId> pruned;
  std::vector<Sample> added;
  double wall_time = 0;
};

// One member of a refinement step's charge set.
struct Charge {
  SampleId id = kNoSample;
  std::int8_t sign = 1;        // +1 valid (attracts), -1 invalid (repels)
  double distance = 0;         // Euclidean distance to the query vertex
  double metric_distance = 0;  // distance in the step's ellipsoidal metric
  std::vector<double> force;   // this charge's contribution (same scale as the step's force)
};

// The ellipsoid of one step. `axis` (the paper's Definition 1): semi-axes radius * v[i] along
// the coordinate axes. `oriented`: a spheroid with semi-axis radius * along_scale on the unit
// vector `axis_direction` and radius * across_scale across it. `ball`: v = 1.
struct Ellipsoid {
  // "axis" | "oriented" | "arm" (the planar arm's distance, link i scaled by v[i]; not an
  // ellipsoid in the coordinates). The step-0 ball is "axis" (or "arm") with v = 1.
  std::string model = "axis";
  std::vector<double> v;
  std::vector<double> axis_direction;        // oriented only
  double along_scale = 1, across_scale = 1;  // oriented only
  double radius = 0;                         // metric distance of the k-th member
};

struct RefinementStep {
  std::uint32_t step = 0;         // 0: the initial ball (force direction = all ones)
  std::vector<double> direction;  // the force vector that shaped this step's ellipsoid
  Ellipsoid ellipsoid;
  std::vector<Charge> charges;    // the k nearest samples under this metric (empty in summary)
  std::vector<double> resultant;  // resultant force of these charges, scale: nearest = 1
  std::uint32_t negatives = 0, positives = 0;
  double phi = 0;  // invalid share of the charge set
};

// One neighbour query: a vertex's neighbours for a batch (computed once, then cached).
struct QueryEvent {
  std::uint64_t iteration = 0;
  std::uint32_t batch = 0;
  std::uint64_t query = 0;  // running index of queries in the run
  SampleId vertex = kNoSample;
  std::vector<double> centre;  // the vertex's coordinates
  std::uint32_t k = 0;
  bool elliptical = false;  // false: a plain Euclidean k-NN (EIT*) with one step
  std::vector<RefinementStep> steps;
  std::uint32_t chosen_step = 0;     // whose charge set became the neighbours (keep=last|best)
  std::vector<SampleId> neighbours;  // final neighbour set (valid members, tree parent/children
                                     // added, known-invalid edges removed)
};

// A change to the forward tree (or, where cheap, the reverse search).
struct TreeEvent {
  enum class Kind : std::uint8_t { kAdd, kRewire, kPrune, kInvalidEdge };
  std::uint64_t iteration = 0;
  std::uint32_t batch = 0;
  Kind kind = Kind::kAdd;
  SampleId parent = kNoSample;  // new parent (source of an invalid edge)
  SampleId child = kNoSample;
  SampleId old_parent = kNoSample;  // rewire only
  double edge_cost = 0;
  double cost_to_come = 0;  // of child after the change
};

struct SolutionEvent {
  std::uint64_t iteration = 0;
  std::uint32_t batch = 0;
  double wall_time = 0;  // seconds since the run began
  double cost = 0;
  bool first = false;
  std::vector<SampleId> path;  // start to goal
};

struct EndEvent {
  std::uint64_t iteration = 0;
  std::uint32_t batch = 0;
  std::string reason;  // "time limit", "batch limit", "cancelled", ...
  double wall_time = 0;
  std::uint64_t samples = 0, invalid_samples = 0, queries = 0, refinement_steps = 0;
  std::uint64_t state_checks = 0, edge_checks = 0;
  double best_cost = std::numeric_limits<double>::infinity();
};

using Event = std::variant<BatchEvent, QueryEvent, TreeEvent, SolutionEvent, EndEvent>;

// The record types of a trace file, in the order of Event's alternatives after the header
// (EventType(event.index() + 1)); the values are also the binary encoding's type bytes.
enum class EventType : std::uint8_t { kHeader = 0, kBatch, kQuery, kTree, kSolution, kEnd };
constexpr int kEventTypeCount = 6;

// An event as stored: the writer numbers events 0, 1, 2, ... in planner order.
struct Record {
  std::uint64_t seq = 0;
  Event event;
};

inline EventType typeOf(const Event& e) {
  return static_cast<EventType>(e.index() + 1);
}

// The EventType of an event struct, at compile time: eventTypeOf<QueryEvent>() == kQuery.
template <class E, std::size_t I = 0>
constexpr EventType eventTypeOf() {
  if constexpr (std::is_same_v<std::variant_alternative_t<I, Event>, E>) {
    return static_cast<EventType>(I + 1);
  } else {
    return eventTypeOf<E, I + 1>();
  }
}

// The one place a record's type becomes its struct: makes `event` hold the alternative of
// `type` and hands it to `f` (a generic callable, called as f(BatchEvent&), f(QueryEvent&),
// ...). False, with `event` untouched, when `type` is the header (no event) or no type at all.
template <class F, std::size_t I = 0>
bool emplaceEventOfType(EventType type, Event& event, F&& f) {
  if constexpr (I < std::variant_size_v<Event>) {
    if (static_cast<std::size_t>(type) == I + 1) {
      f(event.template emplace<I>());
      return true;
    }
    return emplaceEventOfType<F, I + 1>(type, event, std::forward<F>(f));
  } else {
    return false;
  }
}

// "header", "batch", "query", "tree", "solution", "end": the `type` field of a JSON record.
const char* typeName(EventType type);
// "add", "rewire", "prune", "invalid_edge": the `kind` field of a tree record.
const char* kindName(TreeEvent::Kind kind);

}  // namespace fdit::trace
