#include "fdit/trace/trace_index.h"

#include <algorithm>
#include <stdexcept>

#include "fdit/common/input_error.h"
#include "fdit/trace/binary_codec.h"
#include "fdit/trace/index_file.h"
#include "fdit/trace/replay.h"

namespace fdit::trace {
namespace {

std::optional<double> wallTimeOf(const Event& e) {
  if (const auto* b = std::get_if<BatchEvent>(&e)) return b->wall_time;
  if (const auto* s = std::get_if<SolutionEvent>(&e)) return s->wall_time;
  if (const auto* x = std::get_if<EndEvent>(&e)) return x->wall_time;
  return std::nullopt;
}

// Reader checks keep both lists sorted: query numbers increase, batches never go back.
template <class Entry, class Key>
const Entry* findEntry(const std::vector<Entry>& entries, Key key, Key Entry::*field) {
  const auto it = std::lower_bound(entries.begin(), entries.end(), key,
                                   [field](const Entry& e, Key k) { return e.*field < k; });
  if (it == entries.end() || (*it).*field != key) return nullptr;
  return &*it;
}

}  // namespace

TraceIndex TraceIndex::build(TraceReader& reader, bool keep_log) {
  TraceIndex ix;
  ix.compressed_ = reader.compressed();
  ix.has_log_ = keep_log;
  RecordKey key;
  Record record;
  ReplayState state;  // every record is checked, as `fdit trace validate` checks it
  const EncodeOptions log_options;
  bool have_batch = false;
  std::uint32_t last_batch = 0;
  auto log = std::make_shared<std::string>();
  while (reader.advance(key)) {
    const std::uint64_t offset = reader.location().offset;
    decodeChecked(reader, state, record);
    if (key.seq % kStride == 0) ix.checkpoints_.push_back(offset);
    ++ix.counts_[static_cast<int>(key.type)];
    ++ix.records_;
    if (key.type == EventType::kQuery) {
      const auto& q = std::get<QueryEvent>(record.event);
      // decodeChecked has checked chosen_step against the steps.
      const double drop =
          q.steps.size() < 2 ? 0.0 : q.steps.front().phi - q.steps[q.chosen_step].phi;
      ix.queries_.push_back({key.query, key.seq, offset, key.iteration, key.batch,
                             static_cast<std::uint32_t>(q.steps.size()), drop});
    } else if (keep_log) {
      appendBinary(*log, record, log_options);
    }
    if (key.type == EventType::kSolution) ix.solutions_.push_back(key.seq);
    if (const auto t = wallTimeOf(record.event)) ix.timed_.push_back({key.seq, *t});
    if (!have_batch || key.batch != last_batch) {
      ix.batches_.push_back({key.batch, key.seq, offset});
      have_batch = true;
      last_batch = key.batch;
    }
  }
  ix.truncated_ = reader.truncated();
  ix.truncated_at_ = reader.truncatedAt();
  ix.frames_ = reader.frames();
  ix.log_ = *log;
  ix.log_owner_ = std::move(log);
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

std::optional<RecordLocation> TraceIndex::query(std::uint64_t query) const {
  const QueryEntry* e = findEntry(queries_, query, &QueryEntry::query);
  if (!e) return std::nullopt;
  return locate(e->seq, e->offset);
}

std::optional<RecordLocation> TraceIndex::batch(std::uint32_t batch) const {
  const BatchEntry* e = findEntry(batches_, batch, &BatchEntry::batch);
  if (!e) return std::nullopt;
  return locate(e->seq, e->offset);
}

std::vector<std::uint64_t> TraceIndex::queryNumbers() const {
  std::vector<std::uint64_t> out;
  out.reserve(queries_.size());
  for (const auto& e : queries_) out.push_back(e.query);
  return out;
}

std::vector<std::uint32_t> TraceIndex::batchNumbers() const {
  std::vector<std::uint32_t> out;
  out.reserve(batches_.size());
  for (const auto& e : batches_) out.push_back(e.batch);
  return out;
}

IndexedTrace::IndexedTrace(const std::string& path, IndexCache cache) : reader_(path) {
  if (cache == IndexCache::kBesideTrace) {
    if (auto kept = loadIndexFile(path)) {
      index_ = std::move(*kept);
      from_file_ = true;
      return;
    }
  }
  index_ = TraceIndex::build(reader_);
  if (cache == IndexCache::kBesideTrace) saveIndexFile(path, index_);
}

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
  // The record there must be of that batch: an index file with a right CRC and a wrong batch
  // table (a forged one: fuzz_index) would otherwise start the batch at another's record. The
  // key is read, not the record, and the reader then goes back to it.
  reader_.seek(*at);
  RecordKey key;
  if (!reader_.advance(key) || key.batch != batch) changed();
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
  if (!reader_.next(r) || !std::holds_alternative<QueryEvent>(r.event) ||
      std::get<QueryEvent>(r.event).query != query) {
    changed();
  }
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
