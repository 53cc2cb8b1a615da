#include "fdit/planners/informed/edge_memory.h"

#include <algorithm>
#include <utility>

namespace fdit::planners {

EdgeMemory::Memo& EdgeMemory::insert(std::uint64_t k) {
  if (const std::size_t found = find(k); found != kAbsent) return slots_[found].memo;
  if (2 * (used_ + 1) > slots_.size()) grow();
  const std::size_t mask = slots_.size() - 1;
  std::size_t s = home(k);
  while (slots_[s].key != kEmpty) s = (s + 1) & mask;
  slots_[s].key = k;
  slots_[s].memo = Memo{};
  ++used_;
  return slots_[s].memo;
}

void EdgeMemory::grow() {
  std::vector<Slot> old = std::move(slots_);
  const std::size_t capacity = old.empty() ? 64 : 2 * old.size();
  slots_.assign(capacity, Slot{});
  shift_ = 64;
  for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
  const std::size_t mask = capacity - 1;
  for (const Slot& slot : old) {
    if (slot.key == kEmpty) continue;
    std::size_t s = home(slot.key);
    while (slots_[s].key != kEmpty) s = (s + 1) & mask;
    slots_[s] = slot;
  }
}

const std::vector<VertexId> EdgeMemory::kNoPartners;

void EdgeMemory::setStatus(VertexId a, VertexId b, Status status) {
  Memo& m = entry(a, b);
  if (m.status == status) return;
  if (m.status == kBlack || status == kBlack) markBlack(a, b, status == kBlack);
  m.status = status;
}

void EdgeMemory::markBlack(VertexId a, VertexId b, bool black) {
  const VertexId hi = a < b ? b : a;
  if (black_partners_.size() <= hi) black_partners_.resize(std::size_t{hi} + 1);
  auto note = [&](VertexId at, VertexId partner) {
    auto& list = black_partners_[at];
    if (black) {
      list.push_back(partner);
    } else {
      list.erase(std::find(list.begin(), list.end(), partner));
    }
  };
  note(a, b);
  if (b != a) note(b, a);
}

void EdgeMemory::forget(VertexId a, VertexId b) {
  std::size_t hole = find(key(a, b));
  if (hole == kAbsent) return;
  if (slots_[hole].memo.blacklisted()) markBlack(a, b, false);
  // Backward-shift deletion: every later member of the probe run that may sit in the hole
  // moves into it, so that lookups never need tombstones.
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t s = (hole + 1) & mask; slots_[s].key != kEmpty; s = (s + 1) & mask) {
    const std::size_t h = home(slots_[s].key);
    // s may move to the hole when its home is not in the cyclic range (hole, s].
    const bool stays = hole <= s ? (hole < h && h <= s) : (hole < h || h <= s);
    if (stays) continue;
    slots_[hole] = slots_[s];
    hole = s;
  }
  slots_[hole] = Slot{};
  --used_;
}

}  // namespace fdit::planners
