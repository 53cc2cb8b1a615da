#include "fdit/trace/trace_diff.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fdit/trace/binary_codec.h"
#include "fdit/trace/json_codec.h"
#include "fdit/trace/trace_reader.h"

namespace fdit::trace {
namespace {

using Json = nlohmann::json;
using Point = std::vector<double>;

std::string typeName(const Record& r) {
  static const char* kNames[] = {"batch", "query", "tree", "solution", "end"};
  return kNames[r.event.index()];
}

std::uint32_t batchOf(const Record& r) {
  return std::visit([](const auto& e) { return e.batch; }, r.event);
}

std::string idList(const std::vector<SampleId>& ids, std::size_t most = 8) {
  std::string text;
  for (std::size_t i = 0; i < ids.size() && i < most; ++i) {
    text += (i ? " " : "") + std::to_string(ids[i]);
  }
  if (ids.size() > most) text += " ... (" + std::to_string(ids.size()) + ")";
  return ids.empty() ? "none" : text;
}

// One trace read in order, each record also put in a planner-neutral form: samples named by
// their coordinates, not their ids (a planner that keeps invalid samples numbers the valid ones
// differently), invalid samples and the steps that led to a neighbour set left out (they are
// how a planner decides, not what), and no wall-clock field.
struct Reading {
  TraceReader reader;
  TraceDiff::Side& side;
  std::map<SampleId, Point> at;  // every valid sample so far
  std::map<Point, SampleId> id_of;
  std::map<std::pair<std::uint32_t, Point>, std::vector<Point>> queries;  // (batch, centre)
  Record record;
  Json canonical;
  bool exact = false;
  std::string encoded;  // exact: the whole record, wall-clock fields zeroed, in binary

  Reading(const std::string& path, TraceDiff::Side& s, bool whole_records)
      : reader(path), side(s), exact(whole_records) {
    side.planner = reader.header().planner;
  }

  Json point(SampleId id) const {
    const auto it = at.find(id);
    return it == at.end() ? Json(nullptr) : Json(it->second);
  }
  std::vector<Point> points(const std::vector<SampleId>& ids) const {
    std::vector<Point> out;
    for (SampleId id : ids) {
      const auto it = at.find(id);
      if (it != at.end()) out.push_back(it->second);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  bool next() {
    if (!reader.next(record)) {
      side.truncated = reader.truncated();
      return false;
    }
    ++side.records;
    std::visit([&](const auto& e) { take(e); }, record.event);
    if (exact) encodeWhole();
    return true;
  }

  void encodeWhole() {
    Record r = record;
    std::visit(
        [](auto& e) {
          if constexpr (std::is_same_v<std::decay_t<decltype(e)>, BatchEvent> ||
                        std::is_same_v<std::decay_t<decltype(e)>, SolutionEvent> ||
                        std::is_same_v<std::decay_t<decltype(e)>, EndEvent>) {
            e.wall_time = 0;
          }
        },
        r.event);
    encoded.clear();
    appendBinary(encoded, r, EncodeOptions{});
  }

  void take(const BatchEvent& e) {
    ++side.batches;
    std::vector<Point> added;
    for (const Sample& s : e.added) {
      if (s.valid) added.push_back(s.x);
    }
    canonical = {{"type", "batch"},    {"batch", e.batch},         {"k", e.k},
                 {"radius", e.radius}, {"best_cost", e.best_cost}, {"pruned", points(e.pruned)},
                 {"added", added}};
    for (const Sample& s : e.added) {
      if (!s.valid) continue;
      at[s.id] = s.x;
      id_of[s.x] = s.id;
    }
  }
  void take(const QueryEvent& e) {
    ++side.queries;
    std::vector<Point> n = points(e.neighbours);
    canonical = {
        {"type", "query"}, {"batch", e.batch}, {"centre", e.centre}, {"k", e.k}, {"neighbours", n}};
    queries[{e.batch, e.centre}] = std::move(n);
  }
  void take(const TreeEvent& e) {
    ++side.tree;
    canonical = {{"type", "tree"},
                 {"batch", e.batch},
                 {"kind", static_cast<int>(e.kind)},
                 {"parent", point(e.parent)},
                 {"child", point(e.child)},
                 {"old_parent", point(e.old_parent)},
                 {"edge_cost", e.edge_cost},
                 {"cost_to_come", e.cost_to_come}};
  }
  void take(const SolutionEvent& e) {
    ++side.solutions;
    side.final_cost = e.cost;
    Json path = Json::array();
    for (SampleId id : e.path) path.push_back(point(id));
    canonical = {{"type", "solution"}, {"batch", e.batch}, {"cost", e.cost}, {"path", path}};
  }
  void take(const EndEvent& e) {
    canonical = {
        {"type", "end"}, {"batch", e.batch}, {"reason", e.reason}, {"best_cost", e.best_cost}};
  }
};

std::vector<SampleId> idsOf(const std::vector<Point>& ps, const Reading& side) {
  std::vector<SampleId> ids;
  for (const Point& p : ps) ids.push_back(side.id_of.at(p));
  return ids;
}

// What differs between two records in planner-neutral form, in words.
std::string differences(const Reading& a, const Reading& b) {
  std::string fields;
  for (const auto& [key, value] : a.canonical.items()) {
    if (!b.canonical.contains(key) || b.canonical[key] != value) {
      fields += (fields.empty() ? "" : ", ") + key;
    }
  }
  if (fields.empty()) fields = "fields beyond the decisions: steps, charges or counters";
  std::string what = typeName(a.record) + " record";
  if (const auto* qa = std::get_if<QueryEvent>(&a.record.event)) {
    const auto& qb = std::get<QueryEvent>(b.record.event);
    what = "query " + std::to_string(qa->query) + " at vertex " + std::to_string(qa->vertex) +
           " (B: query " + std::to_string(qb.query) + " at vertex " + std::to_string(qb.vertex) +
           ")";
    const std::vector<Point> na = a.points(qa->neighbours), nb = b.points(qb.neighbours);
    if (na != nb) {
      std::vector<Point> only_a, only_b;
      std::set_difference(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(only_a));
      std::set_difference(nb.begin(), nb.end(), na.begin(), na.end(), std::back_inserter(only_b));
      what += ": neighbours only in A: " + idList(idsOf(only_a, a)) +
              "; only in B: " + idList(idsOf(only_b, b)) + " (each trace's ids)";
    }
  }
  return what + " [" + fields + "]";
}

void compareHeaders(const Header& a, const Header& b, std::vector<std::string>& out) {
  auto note = [&out](const std::string& name, const std::string& x, const std::string& y) {
    if (x != y) out.push_back(name + ": " + x + " -> " + y);
  };
  note("planner", a.planner, b.planner);
  note("scene", a.scene_path + " (" + a.scene_hash + ")", b.scene_path + " (" + b.scene_hash + ")");
  note("instance", std::to_string(a.scene_instance), std::to_string(b.scene_instance));
  note("seed", std::to_string(a.seed), std::to_string(b.seed));
  note("batch limit", std::to_string(a.batch_limit), std::to_string(b.batch_limit));
  note("detail", a.detail, b.detail);
  std::map<std::string, std::string> pa(a.parameters.begin(), a.parameters.end());
  std::map<std::string, std::string> pb(b.parameters.begin(), b.parameters.end());
  for (const auto& [name, value] : pa) {
    const auto it = pb.find(name);
    note("parameter " + name, value, it == pb.end() ? "(none)" : it->second);
  }
  for (const auto& [name, value] : pb) {
    if (!pa.count(name)) note("parameter " + name, "(none)", value);
  }
}

}  // namespace

TraceDiff diffTraces(const std::string& path_a, const std::string& path_b,
                     const DiffOptions& options) {
  TraceDiff d;
  d.exact = options.exact;
  Reading a(path_a, d.a, options.exact), b(path_b, d.b, options.exact);
  compareHeaders(a.reader.header(), b.reader.header(), d.header);
  for (;;) {
    const bool more_a = a.next(), more_b = b.next();
    if (!more_a || !more_b) {
      if ((more_a || more_b) && !d.first) {
        const Record& r = more_a ? a.record : b.record;
        d.first = TraceDiff::Divergence{r.seq, batchOf(r),
                                        std::string(more_a ? "B" : "A") + " ends here; " +
                                            (more_a ? "A" : "B") + " goes on with a " +
                                            typeName(r) + " record"};
      }
      // Read the longer one to its end, for its counts and queries.
      while (more_a ? a.next() : more_b ? b.next() : false) {
      }
      break;
    }
    if (!d.first && (a.canonical != b.canonical || a.encoded != b.encoded)) {
      d.first = TraceDiff::Divergence{a.record.seq, batchOf(a.record), differences(a, b)};
    }
  }

  double jaccard = 0, size_a = 0, size_b = 0;
  for (const auto& [key, na] : a.queries) {
    const auto it = b.queries.find(key);
    if (it == b.queries.end()) continue;
    const auto& nb = it->second;
    std::vector<Point> both;
    std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(both));
    const double united = static_cast<double>(na.size() + nb.size() - both.size());
    jaccard += united > 0 ? static_cast<double>(both.size()) / united : 1.0;
    size_a += static_cast<double>(na.size());
    size_b += static_cast<double>(nb.size());
    ++d.matched_queries;
    d.identical_neighbours += na == nb ? 1 : 0;
  }
  if (d.matched_queries > 0) {
    const double n = static_cast<double>(d.matched_queries);
    d.mean_jaccard = jaccard / n;
    d.mean_size_a = size_a / n;
    d.mean_size_b = size_b / n;
  }
  return d;
}

std::string describeDiff(const TraceDiff& d) {
  std::ostringstream s;
  auto side = [&s](const char* name, const TraceDiff::Side& x) {
    s << name << "  " << x.planner << ": " << x.records << " records, " << x.batches << " batches, "
      << x.queries << " queries, " << x.tree << " tree changes, " << x.solutions << " solutions";
    if (x.final_cost) s << ", final cost " << *x.final_cost;
    if (x.truncated) s << " (truncated)";
    s << "\n";
  };
  side("A", d.a);
  side("B", d.b);
  if (d.header.empty()) s << "headers     the same run set-up\n";
  for (const std::string& h : d.header) s << "header      " << h << "\n";
  if (d.first) {
    s << "first       seq " << d.first->seq << " (batch " << d.first->batch
      << "): " << d.first->what << "\n";
  } else {
    s << "first       none: every " << (d.exact ? "field of every record" : "decision")
      << " is the same (wall-clock fields aside)\n";
  }
  char line[200];
  std::snprintf(line, sizeof line,
                "queries     %llu at the same (batch, vertex position) in both; %llu with the same "
                "neighbours; mean Jaccard %.3f; mean neighbours A %.2f, B %.2f\n",
                static_cast<unsigned long long>(d.matched_queries),
                static_cast<unsigned long long>(d.identical_neighbours), d.mean_jaccard,
                d.mean_size_a, d.mean_size_b);
  s << line;
  return s.str();
}

}  // namespace fdit::trace
