#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "fdit/common/rng.h"
#include "fdit/planners/informed/edge_memory.h"

namespace fdit::planners {
namespace {

struct Known {
  std::uint64_t checks = 0;
  int status = 0;  // 1 white, -1 black
};

// Random writes, lookups and forgets over a few hundred vertices against a std::map: the
// table grows many times, probe runs collide, and backward-shift deletion must keep every
// later member of a run reachable.
TEST(EdgeMemory, AgreesWithAMapUnderRandomOperations) {
  StableRng rng(21);
  EdgeMemory memory;
  std::map<std::pair<VertexId, VertexId>, Known> model;
  auto edge = [&] {
    const auto a = static_cast<VertexId>(rng.next() % 300);
    const auto b = static_cast<VertexId>(rng.next() % 300);
    return std::make_pair(a, b);
  };
  auto sorted = [](std::pair<VertexId, VertexId> e) {
    return e.first < e.second ? e : std::make_pair(e.second, e.first);
  };
  for (int op = 0; op < 60000; ++op) {
    const auto e = edge();
    const auto k = sorted(e);
    switch (rng.next() % 5) {
      case 0:
        memory.whitelist(e.first, e.second);
        model[k].status = 1;
        break;
      case 1:
        memory.blacklist(e.first, e.second);
        model[k].status = -1;
        break;
      case 2: {
        const std::uint64_t checks = rng.next() % 50;
        memory.setPerformedChecks(e.first, e.second, checks);
        model[k].checks = checks;
        break;
      }
      case 3:
        memory.forget(e.first, e.second);
        model.erase(k);
        break;
      default:
        break;
    }
    const auto probe = edge();
    const auto it = model.find(sorted(probe));
    const Known expected = it == model.end() ? Known{} : it->second;
    const EdgeMemory::Memo memo = memory.memo(probe.second, probe.first);
    ASSERT_EQ(memo.checks, expected.checks) << "op " << op;
    ASSERT_EQ(memo.whitelisted(), expected.status == 1) << "op " << op;
    ASSERT_EQ(memo.blacklisted(), expected.status == -1) << "op " << op;
    ASSERT_EQ(memory.size(), model.size()) << "op " << op;
    if (op % 97 == 0) {  // the per-vertex black flags against the model, now and then
      std::vector<std::vector<VertexId>> partners(300);
      for (const auto& [pair, known] : model) {
        if (known.status != -1) continue;
        partners[pair.first].push_back(pair.second);
        if (pair.second != pair.first) partners[pair.second].push_back(pair.first);
      }
      for (VertexId v = 0; v < 300; ++v) {
        std::vector<VertexId> listed = memory.blacklistedPartners(v);
        std::sort(listed.begin(), listed.end());
        std::sort(partners[v].begin(), partners[v].end());
        ASSERT_EQ(listed, partners[v]) << "vertex " << v << ", op " << op;
      }
    }
  }
  // Every remembered edge, and a clear() forgets them all.
  for (const auto& [k, known] : model) {
    ASSERT_EQ(memory.performedChecks(k.first, k.second), known.checks);
  }
  memory.clear();
  EXPECT_EQ(memory.size(), 0u);
  for (VertexId v = 0; v < 300; ++v) EXPECT_TRUE(memory.blacklistedPartners(v).empty());
  EXPECT_FALSE(memory.isBlacklisted(model.begin()->first.first, model.begin()->first.second));
}

}  // namespace
}  // namespace fdit::planners
