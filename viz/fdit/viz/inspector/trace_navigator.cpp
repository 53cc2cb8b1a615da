#include "fdit/viz/inspector/trace_navigator.h"

#include <algorithm>

#include "fdit/viz/replay/trace_frames.h"

namespace fdit::viz {
namespace {

void show(InspectorState& state, const Moment& moment) {
  state.moment = moment;
  state.highlighted_charge.reset();
}

}  // namespace

TraceNavigator::TraceNavigator(TraceFrames& frames)
    : frames_(frames),
      queries_(frames.index().queryNumbers()),
      batches_(frames.index().batchNumbers()) {}

std::optional<std::size_t> TraceNavigator::position(std::uint64_t n) const {
  // The reader checks that query numbers only go up, so the list is sorted.
  const auto it = std::lower_bound(queries_.begin(), queries_.end(), n);
  if (it == queries_.end() || *it != n) return std::nullopt;
  return static_cast<std::size_t>(it - queries_.begin());
}

std::uint64_t TraceNavigator::seqOf(std::size_t position) const {
  return frames_.index().query(queries_[position])->seq;
}

const TraceNavigator::QuerySummary& TraceNavigator::summary(std::uint64_t n) {
  const auto known = summaries_.find(n);
  if (known != summaries_.end()) return known->second;
  const trace::QueryEvent q = frames_.query(n);  // UsageError when there is none
  return summaries_[n] = {q.batch, q.steps.size(), q.chosen_step};
}

std::optional<std::size_t> TraceNavigator::after(const Moment& m) const {
  switch (m.kind) {
    case Moment::Kind::kQuery: {
      const auto p = position(m.query);
      if (p && *p + 1 < queries_.size()) return *p + 1;
      return std::nullopt;
    }
    case Moment::Kind::kBatch: {
      // The batch moment holds every record of batch B; what follows starts with batch B + 1.
      const auto next = frames_.index().batch(m.batch + 1);
      if (!next) return std::nullopt;
      for (std::size_t p = 0; p < queries_.size(); ++p) {
        if (seqOf(p) > next->seq) return p;
      }
      return std::nullopt;
    }
    case Moment::Kind::kTime:
    case Moment::Kind::kFinal:
      break;
  }
  return std::nullopt;
}

std::optional<std::size_t> TraceNavigator::before(const Moment& m) const {
  if (queries_.empty()) return std::nullopt;
  switch (m.kind) {
    case Moment::Kind::kQuery: {
      const auto p = position(m.query);
      if (p && *p > 0) return *p - 1;
      return std::nullopt;
    }
    case Moment::Kind::kBatch: {
      const auto next = frames_.index().batch(m.batch + 1);
      if (!next) return queries_.size() - 1;
      std::optional<std::size_t> last;
      for (std::size_t p = 0; p < queries_.size() && seqOf(p) < next->seq; ++p) last = p;
      return last;
    }
    case Moment::Kind::kTime:
    case Moment::Kind::kFinal:
      break;
  }
  return queries_.size() - 1;
}

void TraceNavigator::toFinal(InspectorState& state) const {
  show(state, Moment::final());
}

void TraceNavigator::toBatch(InspectorState& state, std::uint32_t batch) const {
  show(state, Moment::afterBatch(batch));
}

void TraceNavigator::toQuery(InspectorState& state, std::uint64_t n,
                             std::optional<std::size_t> step) {
  const QuerySummary& s = summary(n);
  show(state, Moment::atQuery(n, step.value_or(s.chosen_step)));
}

bool TraceNavigator::nextQuery(InspectorState& state) {
  const auto p = after(state.moment);
  if (!p) return false;
  toQuery(state, queries_[*p]);
  return true;
}

bool TraceNavigator::previousQuery(InspectorState& state) {
  const auto p = before(state.moment);
  if (!p) return false;
  toQuery(state, queries_[*p]);
  return true;
}

bool TraceNavigator::firstQuery(InspectorState& state) {
  if (queries_.empty() ||
      (state.moment.kind == Moment::Kind::kQuery && state.moment.query == queries_.front())) {
    return false;
  }
  toQuery(state, queries_.front());
  return true;
}

bool TraceNavigator::lastQuery(InspectorState& state) {
  if (queries_.empty() ||
      (state.moment.kind == Moment::Kind::kQuery && state.moment.query == queries_.back())) {
    return false;
  }
  toQuery(state, queries_.back());
  return true;
}

bool TraceNavigator::nextStep(InspectorState& state) {
  if (state.moment.kind == Moment::Kind::kQuery &&
      state.moment.step + 1 < summary(state.moment.query).steps) {
    show(state, Moment::atQuery(state.moment.query, state.moment.step + 1));
    return true;
  }
  const auto p = after(state.moment);
  if (!p) return false;
  toQuery(state, queries_[*p], 0);
  return true;
}

bool TraceNavigator::previousStep(InspectorState& state) {
  if (state.moment.kind == Moment::Kind::kQuery && state.moment.step > 0) {
    show(state, Moment::atQuery(state.moment.query, state.moment.step - 1));
    return true;
  }
  const auto p = before(state.moment);
  if (!p) return false;
  toQuery(state, queries_[*p], summary(queries_[*p]).steps - 1);
  return true;
}

std::optional<std::size_t> TraceNavigator::scanForRefined(std::size_t from) {
  // Summaries already read answer without touching the file.
  while (from < queries_.size()) {
    const auto known = summaries_.find(queries_[from]);
    if (known == summaries_.end()) break;
    if (known->second.refined()) return from;
    ++from;
  }
  if (from >= queries_.size()) return std::nullopt;
  trace::IndexedTrace& trace = frames_.trace();
  trace.seekSeq(seqOf(from));
  trace::TraceReader& reader = trace.reader();
  trace::RecordKey key;
  trace::Record record;
  while (reader.advance(key)) {
    if (key.type != trace::EventType::kQuery) continue;
    reader.decode(record);
    const auto& q = std::get<trace::QueryEvent>(record.event);
    const QuerySummary& s = summaries_[q.query] = {q.batch, q.steps.size(), q.chosen_step};
    if (s.refined()) return position(q.query);
  }
  return std::nullopt;
}

bool TraceNavigator::nextRefinedQuery(InspectorState& state) {
  const auto from = after(state.moment);
  if (!from) return false;
  const auto p = scanForRefined(*from);
  if (!p) return false;
  toQuery(state, queries_[*p]);
  return true;
}

bool TraceNavigator::previousRefinedQuery(InspectorState& state) {
  auto p = before(state.moment);
  for (; p; p = *p > 0 ? std::optional<std::size_t>(*p - 1) : std::nullopt) {
    if (summary(queries_[*p]).refined()) {
      toQuery(state, queries_[*p]);
      return true;
    }
  }
  return false;
}

bool TraceNavigator::nextBatch(InspectorState& state) const {
  if (batches_.empty()) return false;
  std::uint32_t next = batches_.front();
  switch (state.moment.kind) {
    case Moment::Kind::kBatch:
      next = state.moment.batch + 1;
      break;
    case Moment::Kind::kQuery: {
      // The moment after the query's batch is done.
      const std::uint64_t seq = frames_.index().query(state.moment.query)->seq;
      for (const std::uint32_t b : batches_) {
        if (frames_.index().batch(b)->seq < seq) next = b;
      }
      break;
    }
    case Moment::Kind::kTime:
    case Moment::Kind::kFinal:
      return false;
  }
  if (next > batches_.back()) return false;
  toBatch(state, next);
  return true;
}

bool TraceNavigator::previousBatch(InspectorState& state) const {
  if (batches_.empty()) return false;
  switch (state.moment.kind) {
    case Moment::Kind::kBatch:
      if (state.moment.batch == batches_.front()) return false;
      toBatch(state, state.moment.batch - 1);
      return true;
    case Moment::Kind::kQuery: {
      // The moment before the query's batch began.
      const std::uint64_t seq = frames_.index().query(state.moment.query)->seq;
      std::optional<std::uint32_t> previous, current;
      for (const std::uint32_t b : batches_) {
        if (frames_.index().batch(b)->seq >= seq) break;
        previous = current;
        current = b;
      }
      if (!previous) return false;
      toBatch(state, *previous);
      return true;
    }
    case Moment::Kind::kTime:
    case Moment::Kind::kFinal:
      toBatch(state, batches_.back());
      return true;
  }
  return false;
}

bool TraceNavigator::pick(InspectorState& state, PickRule rule) {
  const auto n = pickQuery(frames_.trace(), rule);
  if (!n) return false;
  toQuery(state, *n);
  return true;
}

bool pressKey(TraceNavigator& navigator, InspectorState& state, InspectorKey key) {
  switch (key) {
    case InspectorKey::kLeft:
      return navigator.previousStep(state);
    case InspectorKey::kRight:
      return navigator.nextStep(state);
    case InspectorKey::kUp:
      return navigator.previousQuery(state);
    case InspectorKey::kDown:
      return navigator.nextQuery(state);
    case InspectorKey::kPageUp:
      return navigator.previousRefinedQuery(state);
    case InspectorKey::kPageDown:
      return navigator.nextRefinedQuery(state);
    case InspectorKey::kHome:
      return navigator.firstQuery(state);
    case InspectorKey::kEnd:
      return navigator.lastQuery(state);
  }
  return false;
}

}  // namespace fdit::viz
