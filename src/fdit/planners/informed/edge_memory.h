#pragma once

#include <cstdint>
#include <unordered_map>

#include "fdit/planners/informed/vertex.h"

namespace fdit::planners {

// What collision checking has learnt about undirected edges: fully valid (whitelisted),
// invalid (blacklisted), or how many sparse reverse-search checks found nothing yet.
class EdgeMemory {
 public:
  bool isWhitelisted(VertexId a, VertexId b) const { return status(a, b) == kWhite; }
  bool isBlacklisted(VertexId a, VertexId b) const { return status(a, b) == kBlack; }
  std::uint64_t performedChecks(VertexId a, VertexId b) const {
    const auto it = memo_.find(key(a, b));
    return it == memo_.end() ? 0 : it->second.checks;
  }

  void whitelist(VertexId a, VertexId b) { memo_[key(a, b)].status = kWhite; }
  void blacklist(VertexId a, VertexId b) { memo_[key(a, b)].status = kBlack; }
  void setPerformedChecks(VertexId a, VertexId b, std::uint64_t checks) {
    memo_[key(a, b)].checks = checks;
  }
  void forget(VertexId a, VertexId b) { memo_.erase(key(a, b)); }
  void clear() { memo_.clear(); }

 private:
  enum Status : std::int8_t { kUnknown = 0, kWhite = 1, kBlack = -1 };
  struct Memo {
    std::uint64_t checks = 0;
    Status status = kUnknown;
  };
  static std::uint64_t key(VertexId a, VertexId b) {
    const std::uint64_t lo = a < b ? a : b, hi = a < b ? b : a;
    return (hi << 32) | lo;
  }
  Status status(VertexId a, VertexId b) const {
    const auto it = memo_.find(key(a, b));
    return it == memo_.end() ? kUnknown : it->second.status;
  }

  std::unordered_map<std::uint64_t, Memo> memo_;
};

}  // namespace fdit::planners
