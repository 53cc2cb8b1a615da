#include "fdit/trace/replay.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "fdit/common/input_error.h"
#include "fdit/common/populate_pages.h"

namespace fdit::trace {
namespace {

std::string idText(SampleId id) {
  return id == kNoSample ? "none" : std::to_string(id);
}

}  // namespace

void ReplayState::reserve(std::size_t samples, std::size_t coordinates) {
  samples_.reserve(samples);
  if (!coordinates_) {
    coordinates_ = std::make_shared<std::vector<double>>();
    coordinate_count_ = 0;
  }
  if (coordinates_.use_count() == 1) coordinates_->reserve(coordinates);
}

std::size_t ReplayState::addPoint(const std::vector<double>& x) {
  const std::size_t at = coordinate_count_, n = x.size();
  if (!coordinates_) coordinates_ = std::make_shared<std::vector<double>>();
  std::vector<double>& all = *coordinates_;
  const bool shared = coordinates_.use_count() > 1;
  if (all.size() > at) {
    // Another state added past this one's points: the same point there is shared (bitwise, so
    // -0 and NaN are kept as recorded), a different one means an array of this state's own.
    if (all.size() - at >= n &&
        (n == 0 || std::memcmp(all.data() + at, x.data(), n * sizeof(double)) == 0)) {
      coordinate_count_ += n;
      return at;
    }
    if (!shared) {
      all.resize(at);
    }
  }
  if (coordinates_.use_count() > 1 && (all.size() > at || all.size() + n > all.capacity())) {
    auto own = std::make_shared<std::vector<double>>();
    own->reserve(std::max(all.capacity(), 2 * (at + n)));
    own->assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(at));
    coordinates_ = std::move(own);
  }
  coordinates_->insert(coordinates_->end(), x.begin(), x.end());
  coordinate_count_ += n;
  return at;
}

const SampleState* ReplayState::sample(SampleId id) const {
  const auto at = slots_.find(id);
  return at ? &samples_[*at] : nullptr;
}

bool ReplayState::inTree(SampleId id) const {
  const SampleState* s = sample(id);
  return s && s->in_tree;
}

std::vector<std::pair<SampleId, SampleId>> ReplayState::treeEdges() const {
  std::vector<std::pair<SampleId, SampleId>> edges;
  for (const auto& s : samples_) {
    if (s.in_tree && s.parent != kNoSample) edges.emplace_back(s.parent, s.id);
  }
  return edges;
}

SampleState& ReplayState::known(SampleId id, const char* role) {
  const auto at = slots_.find(id);
  if (!at) throw ReplayError(std::string(role) + " " + idText(id) + " is a sample no batch added");
  return samples_[*at];
}

SampleState& ReplayState::alive(SampleId id, const char* role) {
  SampleState& s = known(id, role);
  if (!s.alive) {
    throw ReplayError(std::string(role) + " " + idText(id) + " was pruned in batch " +
                      std::to_string(s.batch_pruned));
  }
  return s;
}

void decodeChecked(TraceReader& reader, ReplayState& state, Record& out) {
  reader.decode(out);
  try {
    state.apply(out);
  } catch (const ReplayError& e) {
    throw InputError({reader.path()}, "record " + std::to_string(out.seq) + " at byte " +
                                          std::to_string(reader.location().offset) + " (a " +
                                          typeName(typeOf(out.event)) + " record): " + e.what());
  }
}

void ReplayState::apply(const Record& record) {
  std::visit(
      [&](const auto& e) {
        iteration_ = e.iteration;
        batch_ = e.batch;
      },
      record.event);
  if (const auto* b = std::get_if<BatchEvent>(&record.event)) applyBatch(*b);
  if (const auto* q = std::get_if<QueryEvent>(&record.event)) applyQuery(*q);
  if (const auto* t = std::get_if<TreeEvent>(&record.event)) applyTree(*t);
  if (const auto* s = std::get_if<SolutionEvent>(&record.event)) applySolution(*s);
  if (const auto* e = std::get_if<EndEvent>(&record.event)) {
    end_ = *e;
    wall_time_ = e->wall_time;
  }
  ++records_;
}

void ReplayState::applySkippedQuery(const RecordKey& key) {
  iteration_ = key.iteration;
  batch_ = key.batch;
  ++queries_;
  last_query_ = key.query;
  ++records_;
}

void ReplayState::applyBatch(const BatchEvent& e) {
  for (SampleId id : e.pruned) {
    SampleState& s = alive(id, "pruned sample");
    s.alive = false;
    s.batch_pruned = e.batch;
    --alive_;
    if (s.in_tree) {
      s.in_tree = false;
      s.parent = kNoSample;
      --tree_size_;
    }
  }
  // The room the added samples and their points fill, put in place in one call each rather
  // than a page fault every 4 KiB (at a big run's end a replay fills some 3,000 fresh pages).
  std::size_t coordinates = 0;
  for (const Sample& a : e.added) coordinates += a.x.size();
  populateRoom(samples_, e.added.size());
  if (coordinates_ && coordinates_->size() == coordinate_count_) {
    populateRoom(*coordinates_, coordinates);
  }
  for (const Sample& a : e.added) {
    if (a.id == kNoSample) throw ReplayError("an added sample has the reserved id " + idText(a.id));
    if (const auto at = slots_.find(a.id)) {
      throw ReplayError("added sample " + std::to_string(a.id) + " was already added in batch " +
                        std::to_string(samples_[*at].batch_added));
    }
    slots_.insert(a.id, samples_.size());
    SampleState s;
    s.id = a.id;
    s.point_offset = addPoint(a.x);
    s.point_size = static_cast<std::uint32_t>(a.x.size());
    s.valid = a.valid;
    s.batch_added = e.batch;
    samples_.push_back(std::move(s));
    ++alive_;
  }
  wall_time_ = e.wall_time;
}

void ReplayState::applyQuery(const QueryEvent& e) {
  alive(e.vertex, "query vertex");
  for (const auto& step : e.steps) {
    // A charge may have left the graph: charge_pool=all_drawn keeps every drawn sample.
    for (const auto& c : step.charges) known(c.id, "charge");
  }
  for (SampleId n : e.neighbours) alive(n, "neighbour");
  ++queries_;
  last_query_ = e.query;
}

void ReplayState::applyTree(const TreeEvent& e) {
  using Kind = TreeEvent::Kind;
  if (e.kind == Kind::kInvalidEdge) {
    known(e.parent, "invalid edge source");
    known(e.child, "invalid edge target");
    invalid_.emplace_back(e.parent, e.child);
    return;
  }
  SampleState& child = alive(e.child, "tree child");
  switch (e.kind) {
    case Kind::kAdd: {
      SampleState& parent = alive(e.parent, "tree parent");
      if (child.in_tree) {
        throw ReplayError("add: child " + idText(e.child) + " is already in the tree (parent " +
                          idText(child.parent) + "); a new parent is a rewire");
      }
      if (!parent.in_tree) {  // the root
        parent.in_tree = true;
        ++tree_size_;
      }
      child.in_tree = true;
      ++tree_size_;
      break;
    }
    case Kind::kRewire:
      alive(e.parent, "tree parent");
      if (!child.in_tree) {
        throw ReplayError("rewire: child " + idText(e.child) + " is not in the tree");
      }
      if (e.old_parent != kNoSample && e.old_parent != child.parent) {
        throw ReplayError("rewire: child " + idText(e.child) + " has parent " +
                          idText(child.parent) + ", not old_parent " + idText(e.old_parent));
      }
      break;
    case Kind::kPrune:
      if (!child.in_tree) {
        throw ReplayError("prune: child " + idText(e.child) + " is not in the tree");
      }
      child.in_tree = false;
      child.parent = kNoSample;
      --tree_size_;
      return;
    case Kind::kInvalidEdge:
      break;
  }
  child.parent = e.parent;
  child.edge_cost = e.edge_cost;
  child.cost_to_come = e.cost_to_come;
}

void ReplayState::applySolution(const SolutionEvent& e) {
  for (SampleId id : e.path) known(id, "path vertex");
  solutions_.push_back(e);
  if (!best_ || e.cost < best_->cost) best_ = e;
  wall_time_ = e.wall_time;
}

}  // namespace fdit::trace
