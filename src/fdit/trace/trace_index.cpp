#include "fdit/trace/trace_index.h"

#include <algorithm>
#include <stdexcept>

#include "fdit/common/input_error.h"
#include "fdit/trace/replay.h"

namespace fdit::trace {

TraceIndex TraceIndex::build(TraceReader& reader) {
  TraceIndex ix;
  ix.compressed_ = reader.compressed();
  RecordKey key;
  Record record;
  ReplayState state;  // every record is checked, as `fdit trace validate` checks it
  bool have_batch = false;
  std::uint32_t last_batch = 0;
  while (reader.advance(key)) {
    const std::uint64_t offset = reader.location().offset;
    decodeChecked(reader, state, record);
    if (key.seq % kStride == 0) ix.checkpoints_.push_back(offset);
    ++ix.counts_[static_cast<int>(key.type)];
    ++ix.records_;
    if (key.type == EventType::kQuery) ix.queries_.push_back({key.query, key.seq, offset});
    if (key.type == EventType::kSolution) ix.solutions_.push_back(key.seq);
    if (!have_batch || key.batch != last_batch) {
      ix.batches_.push_back({key.batch, key.seq, offset});
      have_batch = true;
      last_batch = key.batch;
    }
  }
  ix.truncated_ = reader.truncated();
  ix.truncated_at_ = reader.truncatedAt();
  ix.frames_ = reader.frames();
  return ix;
}

RecordLocation TraceIndex::locate(std::uint64_t seq, std::uint64_t offset) const {
  RecordLocation at{{offset, offset}, offset, seq};
  if (compressed_) {
    const auto it = std::upper_bound(
        frames_.begin(), frames_.end(), offset,
        [](std::uint64_t o, const RestartPoint& p) { return o < p.decoded_offset; });
    at.restart = it == frames_.begin() ? RestartPoint{} : *std::prev(it);
  }
  return at;
}

std::optional<RecordLocation> TraceIndex::seq(std::uint64_t seq) const {
  if (seq >= records_) return std::nullopt;
  const std::uint64_t c = seq / kStride;
  return locate(c * kStride, checkpoints_[c]);
}

std::optional<RecordLocation> TraceIndex::find(const TraceIndex& index,
                                               const std::vector<Entry>& entries,
                                               std::uint64_t key) {
  // Reader checks keep both lists sorted: query numbers increase, batches never go back.
  const auto it = std::lower_bound(entries.begin(), entries.end(), key,
                                   [](const Entry& e, std::uint64_t k) { return e.key < k; });
  if (it == entries.end() || it->key != key) return std::nullopt;
  return index.locate(it->seq, it->offset);
}

std::optional<RecordLocation> TraceIndex::query(std::uint64_t query) const {
  return find(*this, queries_, query);
}

std::optional<RecordLocation> TraceIndex::batch(std::uint32_t batch) const {
  return find(*this, batches_, batch);
}

std::vector<std::uint64_t> TraceIndex::queryNumbers() const {
  std::vector<std::uint64_t> out;
  out.reserve(queries_.size());
  for (const auto& e : queries_) out.push_back(e.key);
  return out;
}

std::vector<std::uint32_t> TraceIndex::batchNumbers() const {
  std::vector<std::uint32_t> out;
  out.reserve(batches_.size());
  for (const auto& e : batches_) out.push_back(static_cast<std::uint32_t>(e.key));
  return out;
}

IndexedTrace::IndexedTrace(const std::string& path)
    : reader_(path), index_(TraceIndex::build(reader_)) {}

void IndexedTrace::seekSeq(std::uint64_t seq) {
  const auto at = index_.seq(seq);
  if (!at) {
    throw std::out_of_range(reader_.path() + " has no record " + std::to_string(seq) + " (it has " +
                            std::to_string(index_.records()) + ")");
  }
  reader_.seek(*at);
  RecordKey key;
  for (std::uint64_t s = at->seq; s < seq; ++s) {  // at most kStride - 1 records
    if (!reader_.advance(key)) changed();
  }
}

void IndexedTrace::changed() const {
  throw InputError({reader_.path()}, "the file changed after it was indexed");
}

void IndexedTrace::seekBatch(std::uint32_t batch) {
  const auto at = index_.batch(batch);
  if (!at) throw std::out_of_range(reader_.path() + " has no batch " + std::to_string(batch));
  reader_.seek(*at);
}

Record IndexedTrace::readSeq(std::uint64_t seq) {
  seekSeq(seq);
  Record r;
  if (!reader_.next(r)) changed();
  return r;
}

QueryEvent IndexedTrace::readQuery(std::uint64_t query) {
  const auto at = index_.query(query);
  if (!at) {
    throw std::out_of_range(reader_.path() + " has no query " + std::to_string(query) +
                            " (it has " + std::to_string(index_.queries()) + " queries)");
  }
  reader_.seek(*at);
  Record r;
  if (!reader_.next(r) || !std::holds_alternative<QueryEvent>(r.event)) changed();
  return std::get<QueryEvent>(std::move(r.event));
}

RefinementStep IndexedTrace::readStep(std::uint64_t query, std::size_t step) {
  QueryEvent q = readQuery(query);
  if (step >= q.steps.size()) {
    throw std::out_of_range("query " + std::to_string(query) + " of " + reader_.path() + " has " +
                            std::to_string(q.steps.size()) + " steps, so no step " +
                            std::to_string(step));
  }
  return std::move(q.steps[step]);
}

}  // namespace fdit::trace
