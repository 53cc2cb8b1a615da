#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fdit/planners/informed/vertex.h"

namespace fdit::planners {

// What collision checking has learnt about undirected edges: fully valid (whitelisted),
// invalid (blacklisted), or how many sparse reverse-search checks found nothing yet.
//
// The search asks about every edge it queues, most of which nothing is known of yet; a vertex
// with no remembered edge at all answers "unknown" without a lookup. The rest go to an
// open-addressing table (linear probing, a power-of-two size, a multiplicative hash): the
// reference planner asks about hundreds of edges a query, and std::unordered_map's division by
// a prime and node chase were most of InformedSearch::edgeEffort's time. Nothing iterates the
// table, so its layout decides nothing.
class EdgeMemory {
  enum Status : std::int8_t { kUnknown = 0, kWhite = 1, kBlack = -1 };

 public:
  struct Memo {
    std::uint64_t checks = 0;
    Status status = kUnknown;
    bool whitelisted() const { return status == kWhite; }
    bool blacklisted() const { return status == kBlack; }
  };

  // Everything known of the edge, in one lookup.
  Memo memo(VertexId a, VertexId b) const {
    if (!touched(a) || !touched(b)) return {};
    const std::size_t slot = find(key(a, b));
    return slot == kAbsent ? Memo{} : slots_[slot].memo;
  }
  bool isWhitelisted(VertexId a, VertexId b) const { return memo(a, b).whitelisted(); }
  bool isBlacklisted(VertexId a, VertexId b) const { return memo(a, b).blacklisted(); }
  std::uint64_t performedChecks(VertexId a, VertexId b) const { return memo(a, b).checks; }
  // The other ends of v's blacklisted edges, in no particular order (none of the search's
  // decisions depends on it): a handful for the few vertices that have any, so that a caller
  // asking about many of v's edges checks the list instead of looking each one up.
  const std::vector<VertexId>& blacklistedPartners(VertexId v) const {
    return v < black_partners_.size() ? black_partners_[v] : kNoPartners;
  }

  void whitelist(VertexId a, VertexId b) { setStatus(a, b, kWhite); }
  void blacklist(VertexId a, VertexId b) { setStatus(a, b, kBlack); }
  void setPerformedChecks(VertexId a, VertexId b, std::uint64_t checks) {
    entry(a, b).checks = checks;
  }
  // The vertices stay marked: the mark only says "look it up".
  void forget(VertexId a, VertexId b);
  void clear() {
    slots_.clear();
    used_ = 0;
    touched_.clear();
    black_partners_.clear();
  }
  std::size_t size() const { return used_; }

 private:
  // Never a key: key() of two vertex ids below kNoVertex.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr std::size_t kAbsent = ~std::size_t{0};
  struct Slot {
    std::uint64_t key = kEmpty;
    Memo memo;
  };

  bool touched(VertexId v) const { return v < touched_.size() && touched_[v]; }
  Memo& entry(VertexId a, VertexId b) {
    const VertexId hi = a < b ? b : a;
    if (touched_.size() <= hi) touched_.resize(std::size_t{hi} + 1, 0);
    touched_[a] = touched_[b] = 1;
    return insert(key(a, b));
  }
  static std::uint64_t key(VertexId a, VertexId b) {
    const std::uint64_t lo = a < b ? a : b, hi = a < b ? b : a;
    return (hi << 32) | lo;
  }
  std::size_t home(std::uint64_t k) const {
    // Fibonacci hashing: the top bits of the product, which every bit of the key moves.
    return static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  std::size_t find(std::uint64_t k) const {
    if (slots_.empty()) return kAbsent;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t s = home(k);; s = (s + 1) & mask) {
      if (slots_[s].key == k) return s;
      if (slots_[s].key == kEmpty) return kAbsent;
    }
  }
  Memo& insert(std::uint64_t k);
  void setStatus(VertexId a, VertexId b, Status status);
  // Notes at both ends that their edge turns black (true) or stops being black (false).
  void markBlack(VertexId a, VertexId b, bool black);
  static const std::vector<VertexId> kNoPartners;
  void grow();

  std::vector<Slot> slots_;  // empty, or a power of two of them, at most 1/2 used
  std::size_t used_ = 0;
  unsigned shift_ = 64;                // 64 - log2(slots_.size())
  std::vector<std::uint8_t> touched_;  // per vertex: 1 once any of its edges was remembered
  std::vector<std::vector<VertexId>> black_partners_;  // per vertex: blacklistedPartners()
};

}  // namespace fdit::planners
