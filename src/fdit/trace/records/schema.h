#pragma once

// The field list of every fdit-trace/1 record: names, order and nesting, written once. The JSON
// and binary encoders and decoders all walk these functions, so a field added here appears in
// both encodings, in both directions (docs/trace-format.md documents the same list).
//
// A visitor V offers
//   v.field(name, value)      a scalar, string, number list, id list or the parameter list
//   v.list(name, items)       a list of records, each described by describe(v, item)
//   v.group(prefix, record)   a record whose fields are written inline, names prefixed
// and is called with const records (encoders) or mutable ones (decoders).
//
// Every event starts with iteration and batch (after type and seq, which the codecs add), and
// a query continues with its query number: indexers read these from a record's first bytes.

#include <type_traits>

#include "fdit/trace/records/events.h"

namespace fdit::trace {

template <class T, class U>
using IfIs = std::enable_if_t<std::is_same_v<std::remove_const_t<T>, U>, int>;

template <class V, class T, IfIs<T, Header> = 0>
void describe(V& v, T& h) {
  v.field("schema", h.schema);  // first: a reader checks it before anything else
  v.field("tool_version", h.tool_version);
  v.field("git_commit", h.git_commit);
  v.field("planner", h.planner);
  v.field("parameters", h.parameters);
  v.field("seed", h.seed);
  v.field("dimension", h.dimension);
  v.field("lower", h.lower);
  v.field("upper", h.upper);
  v.field("detail", h.detail);
  v.field("time_limit", h.time_limit);
  v.field("batch_limit", h.batch_limit);
  v.field("start_time", h.start_time);
  v.field("scene_path", h.scene_path);
  v.field("scene_hash", h.scene_hash);
  v.field("scene_instance", h.scene_instance);
  v.field("scene_yaml", h.scene_yaml);  // last: long, multi-line
}

template <class V, class T, IfIs<T, Sample> = 0>
void describe(V& v, T& s) {
  v.field("id", s.id);
  v.field("x", s.x);
  v.field("valid", s.valid);
}

template <class V, class T, IfIs<T, BatchEvent> = 0>
void describe(V& v, T& e) {
  v.field("iteration", e.iteration);
  v.field("batch", e.batch);
  v.field("informed_measure", e.informed_measure);
  v.field("best_cost", e.best_cost);
  v.field("k", e.k);
  v.field("radius", e.radius);
  v.field("wall_time", e.wall_time);
  v.field("pruned", e.pruned);
  v.list("added", e.added);
}

template <class V, class T, IfIs<T, Charge> = 0>
void describe(V& v, T& c) {
  v.field("id", c.id);
  v.field("sign", c.sign);
  v.field("distance", c.distance);
  v.field("metric_distance", c.metric_distance);
  v.field("force", c.force);
}

template <class V, class T, IfIs<T, Ellipsoid> = 0>
void describe(V& v, T& e) {
  v.field("model", e.model);
  v.field("v", e.v);
  v.field("axis_direction", e.axis_direction);
  v.field("along_scale", e.along_scale);
  v.field("across_scale", e.across_scale);
  v.field("radius", e.radius);
}

// Encoders at the summary detail level write `charges` as an empty list.
template <class V, class T, IfIs<T, RefinementStep> = 0>
void describe(V& v, T& s) {
  v.field("step", s.step);
  v.field("direction", s.direction);
  v.group("ellipsoid_", s.ellipsoid);
  v.field("resultant", s.resultant);
  v.field("negatives", s.negatives);
  v.field("positives", s.positives);
  v.field("phi", s.phi);
  v.list("charges", s.charges);
}

template <class V, class T, IfIs<T, QueryEvent> = 0>
void describe(V& v, T& e) {
  v.field("iteration", e.iteration);
  v.field("batch", e.batch);
  v.field("query", e.query);
  v.field("vertex", e.vertex);
  v.field("k", e.k);
  v.field("elliptical", e.elliptical);
  v.field("chosen_step", e.chosen_step);
  v.field("centre", e.centre);
  v.field("neighbours", e.neighbours);
  v.list("steps", e.steps);
}

template <class V, class T, IfIs<T, TreeEvent> = 0>
void describe(V& v, T& e) {
  v.field("iteration", e.iteration);
  v.field("batch", e.batch);
  v.field("kind", e.kind);
  v.field("parent", e.parent);
  v.field("child", e.child);
  v.field("old_parent", e.old_parent);
  v.field("edge_cost", e.edge_cost);
  v.field("cost_to_come", e.cost_to_come);
}

template <class V, class T, IfIs<T, SolutionEvent> = 0>
void describe(V& v, T& e) {
  v.field("iteration", e.iteration);
  v.field("batch", e.batch);
  v.field("wall_time", e.wall_time);
  v.field("cost", e.cost);
  v.field("first", e.first);
  v.field("path", e.path);
}

template <class V, class T, IfIs<T, EndEvent> = 0>
void describe(V& v, T& e) {
  v.field("iteration", e.iteration);
  v.field("batch", e.batch);
  v.field("reason", e.reason);
  v.field("wall_time", e.wall_time);
  v.field("samples", e.samples);
  v.field("invalid_samples", e.invalid_samples);
  v.field("queries", e.queries);
  v.field("refinement_steps", e.refinement_steps);
  v.field("state_checks", e.state_checks);
  v.field("edge_checks", e.edge_checks);
  v.field("best_cost", e.best_cost);
}

}  // namespace fdit::trace
