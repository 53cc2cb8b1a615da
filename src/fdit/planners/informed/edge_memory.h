#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "fdit/planners/informed/vertex.h"

namespace fdit::planners {

// What collision checking has learnt about undirected edges: fully valid (whitelisted),
// invalid (blacklisted), or how many sparse reverse-search checks found nothing yet.
//
// The search asks about every edge it queues, most of which nothing is known of yet; a vertex
// with no remembered edge at all answers "unknown" without a hash lookup.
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
    const auto it = memo_.find(key(a, b));
    return it == memo_.end() ? Memo{} : it->second;
  }
  bool isWhitelisted(VertexId a, VertexId b) const { return memo(a, b).whitelisted(); }
  bool isBlacklisted(VertexId a, VertexId b) const { return memo(a, b).blacklisted(); }
  std::uint64_t performedChecks(VertexId a, VertexId b) const { return memo(a, b).checks; }

  void whitelist(VertexId a, VertexId b) { entry(a, b).status = kWhite; }
  void blacklist(VertexId a, VertexId b) { entry(a, b).status = kBlack; }
  void setPerformedChecks(VertexId a, VertexId b, std::uint64_t checks) {
    entry(a, b).checks = checks;
  }
  // The vertices stay marked: the mark only says "look it up".
  void forget(VertexId a, VertexId b) { memo_.erase(key(a, b)); }
  void clear() {
    memo_.clear();
    touched_.clear();
  }

 private:
  bool touched(VertexId v) const { return v < touched_.size() && touched_[v]; }
  Memo& entry(VertexId a, VertexId b) {
    const VertexId hi = a < b ? b : a;
    if (touched_.size() <= hi) touched_.resize(std::size_t{hi} + 1, 0);
    touched_[a] = touched_[b] = 1;
    return memo_[key(a, b)];
  }
  static std::uint64_t key(VertexId a, VertexId b) {
    const std::uint64_t lo = a < b ? a : b, hi = a < b ? b : a;
    return (hi << 32) | lo;
  }
  std::unordered_map<std::uint64_t, Memo> memo_;
  std::vector<std::uint8_t> touched_;  // per vertex: 1 once any of its edges was remembered
};

}  // namespace fdit::planners
