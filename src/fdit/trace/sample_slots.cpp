#include "fdit/trace/sample_slots.h"

#include <algorithm>

namespace fdit::trace {

std::optional<std::size_t> SampleSlots::find(SampleId id) const {
  if (sparse_) {
    const auto it = map_.find(id);
    if (it == map_.end()) return std::nullopt;
    return it->second;
  }
  if (id >= dense_.size() || dense_[id] == kEmpty) return std::nullopt;
  return dense_[id];
}

void SampleSlots::insert(SampleId id, std::size_t position) {
  ++count_;
  // Dense while the table stays within a small multiple of the samples it holds.
  const std::size_t allowed = 2 * count_ + 65536;
  if (!sparse_ && (id >= allowed || position >= kEmpty)) goSparse();
  if (sparse_) {
    map_.emplace(id, position);
    return;
  }
  if (id >= dense_.size()) {
    dense_.resize(std::max<std::size_t>(static_cast<std::size_t>(id) + 1, 2 * dense_.size()),
                  kEmpty);
  }
  dense_[id] = static_cast<std::uint32_t>(position);
}

void SampleSlots::goSparse() {
  for (std::size_t id = 0; id < dense_.size(); ++id) {
    if (dense_[id] != kEmpty) map_.emplace(static_cast<SampleId>(id), dense_[id]);
  }
  dense_.clear();
  dense_.shrink_to_fit();
  sparse_ = true;
}

}  // namespace fdit::trace
