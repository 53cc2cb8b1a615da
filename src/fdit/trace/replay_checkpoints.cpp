#include "fdit/trace/replay_checkpoints.h"

#include <algorithm>

#include "fdit/common/input_error.h"
#include "fdit/trace/binary_codec.h"
#include "fdit/trace/index_file.h"

namespace fdit::trace {

ReplayCheckpoints::ReplayCheckpoints(const TraceIndex& index, std::string path, Keep keep)
    : index_(index), path_(std::move(path)), keep_(keep) {
  if (!index.hasReplayLog()) {
    throw std::logic_error("ReplayCheckpoints needs an index built with its replay log");
  }
  kept_.emplace(0, Kept{{}, {}, true});
}

std::uint64_t ReplayCheckpoints::firstTimedAfter(double time) const {
  for (const auto& t : index_.timedEntries()) {
    if (t.wall_time > time) return t.seq;
  }
  return index_.records();
}

void ReplayCheckpoints::applyNext(Cursor& at, ReplayState& state, Record& scratch) const {
  const auto& queries = index_.queryEntries();
  if (at.query < queries.size() && queries[at.query].seq == at.seq) {
    const auto& q = queries[at.query];
    state.applySkippedQuery({EventType::kQuery, q.seq, q.iteration, q.batch, q.query});
    ++at.query;
  } else {
    const std::string_view log = index_.replayLog();
    const auto damaged = [&] {
      throw InputError({indexPathFor(path_)},
                       "the index's replay log has no whole record " + std::to_string(at.seq) +
                           " (the index is damaged; delete it to rebuild it)");
    };
    if (log.size() - at.log_offset < kFrameHeaderSize) damaged();
    const FrameHeader fh = readFrameHeader(log.data() + at.log_offset);
    if (log.size() - at.log_offset - kFrameHeaderSize < fh.body_size) damaged();
    try {
      decodeBinary(log.substr(at.log_offset + kFrameHeaderSize, fh.body_size), scratch);
    } catch (const DecodeError&) {
      damaged();
    }
    if (scratch.seq != at.seq) damaged();
    state.apply(scratch);
    at.log_offset += kFrameHeaderSize + fh.body_size;
  }
  ++at.seq;
}

void ReplayCheckpoints::keep(const Cursor& at, const ReplayState& state, bool spaced) {
  const auto there = kept_.find(at.seq);
  if (there != kept_.end()) {  // no copy: a moment near one seen before passes one kept
    there->second.spaced = there->second.spaced || spaced;
    return;
  }
  kept_.emplace(at.seq, Kept{at, state, spaced});
}

void ReplayCheckpoints::keepMoment(ReplayState&& state) {
  if (keep_ == Keep::kNone || !reached_ || state.records() != reached_->seq) return;
  const Cursor at = *reached_;
  reached_.reset();
  if (kept_.count(at.seq) != 0) return;  // replayed from a checkpoint at the moment itself
  kept_.emplace(at.seq, Kept{at, std::move(state), false});
  near_.push_back(at.seq);
  while (near_.size() > kNear) {
    const auto old = kept_.find(near_.front());
    if (old != kept_.end() && !old->second.spaced && old->first != 0) kept_.erase(old);
    near_.pop_front();
  }
}

ReplayState ReplayCheckpoints::before(std::uint64_t seq) {
  ReplayState state;
  before(seq, state);
  return state;
}

void ReplayCheckpoints::before(std::uint64_t seq, ReplayState& state) {
  if (seq > index_.records()) {
    throw std::out_of_range(path_ + " has no record " + std::to_string(seq));
  }
  auto from = std::prev(kept_.upper_bound(seq));
  Cursor at = from->second.at;
  // Every coordinate the log adds takes 8 of its bytes and every sample at least 16 (an id and
  // a point of 1 or more), so this is room enough for the rest of the log, reserved not
  // touched: the checkpoint's samples are copied into it and the replay's are added without
  // regrowing the array onto fresh pages (which, at the end of a big run, costs more than the
  // replay). The points are shared with the checkpoint, so only a replay from the start
  // reserves room for them, after the copy (which takes the checkpoint's array, none there).
  const std::size_t rest = index_.replayLog().size() - at.log_offset;
  state.reserve(from->second.state.samples().size() + rest / 16, 0);
  state = from->second.state;
  if (at.log_offset == 0) state.reserve(0, rest / 8);
  // From the second call on, batch starts this replay passes a kSpread-th of the log apart
  // become checkpoints, so one replay of the whole run copies the state some kSpread times, not
  // once a batch; a one-shot render (one call, or Keep::kNone) copies it never. The moment
  // asked for becomes one when its caller hands the state back (keepMoment), without a copy.
  const auto& batches = index_.batchEntries();
  auto next =
      std::upper_bound(batches.begin(), batches.end(), at.seq,
                       [](std::uint64_t s, const TraceIndex::BatchEntry& b) { return s < b.seq; });
  const std::size_t spacing = index_.replayLog().size() / kSpread + 1;
  std::size_t last_kept = at.log_offset;
  const bool spaced = calls_++ > 0;
  Record scratch;
  for (;;) {
    if (keep_ == Keep::kCheckpoints && next != batches.end() && next->seq == at.seq) {
      if (spaced && at.log_offset - last_kept >= spacing) {
        keep(at, state, true);
        last_kept = at.log_offset;
      }
      ++next;
    }
    if (at.seq == seq) {
      reached_ = at;
      break;
    }
    try {
      applyNext(at, state, scratch);
    } catch (const ReplayError& e) {
      throw InputError({path_}, "record " + std::to_string(at.seq) +
                                    " (as its index's replay log holds it) contradicts the "
                                    "records before it: " +
                                    e.what());
    }
  }
}

bool ReplayCheckpoints::warm(std::chrono::steady_clock::duration budget) {
  Warming& w = warming_;
  if (w.done || keep_ == Keep::kNone) return false;
  const auto until = std::chrono::steady_clock::now() + budget;
  const auto& batches = index_.batchEntries();
  const std::size_t spacing = index_.replayLog().size() / kSpread + 1;
  Record scratch;
  if (w.at.seq == 0) {  // room for the whole log, as before() reserves it (not touched)
    const std::size_t log = index_.replayLog().size();
    w.state.reserve(log / 16, log / 8);
  }
  try {
    while (w.at.seq < index_.records()) {
      if (w.next_batch < batches.size() && batches[w.next_batch].seq == w.at.seq) {
        if (w.at.log_offset - w.last_kept >= spacing) {
          keep(w.at, w.state, true);
          w.last_kept = w.at.log_offset;
        }
        ++w.next_batch;
      }
      applyNext(w.at, w.state, scratch);
      if (w.at.seq % 64 == 0 && std::chrono::steady_clock::now() >= until) return true;
    }
  } catch (const std::exception&) {
    // Left for the jump that reaches the record, which says what is wrong with it.
  }
  w.done = true;
  w.state = ReplayState();
  return false;
}

}  // namespace fdit::trace
