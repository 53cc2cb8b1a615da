// `fdit render --pick RULE` answers from the index's query table (each query's steps and Phi
// drop): on real planner traces, every rule picks the query a scan of every query picks.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <tuple>

#include "fdit/trace/trace_index.h"
#include "fdit/viz/replay/query_pick.h"
#include "support/run_command.h"

namespace fdit {
namespace {

TEST(PickIndex, EveryRulePicksWhatAScanOfEveryQueryPicks) {
  const std::string dir = testing::TempDir() + "pick-index";
  std::filesystem::create_directories(dir);
  int refined = 0;
  for (const auto& [scene, planner, seed] :
       std::initializer_list<std::tuple<const char*, const char*, int>>{{"corridor-2d", "fdit", 1},
                                                                        {"corridor-2d", "fdit", 2},
                                                                        {"corridor-2d", "fdit", 3},
                                                                        {"corridor-2d", "eit", 3},
                                                                        {"dw-r4", "fdit", 1},
                                                                        {"rr-r4", "fdit", 2}}) {
    const std::string trace =
        dir + "/" + scene + "-" + planner + "-" + std::to_string(seed) + ".fdtrace";
    const auto plan = runCommand(
        fditCommand("plan --scene scenes/" + std::string(scene) + ".yaml --planner " + planner +
                    " --seed " + std::to_string(seed) + " --batches 3 --trace '" + trace + "'"));
    ASSERT_EQ(plan.exit_code, 0) << plan.output;
    trace::IndexedTrace t(trace, trace::IndexCache::kMemory);
    for (viz::PickRule rule :
         {viz::PickRule::kFirstRefined, viz::PickRule::kMostSteps, viz::PickRule::kMaxPhiDrop}) {
      const auto by_index = viz::pickQuery(t, rule);
      EXPECT_EQ(by_index, viz::pickQueryByScan(t, rule)) << trace << " " << viz::pickRuleName(rule);
      refined += by_index.has_value();
      // The entry's score is the query's own.
      if (by_index) {
        const auto& entries = t.index().queryEntries();
        const auto entry = std::find_if(entries.begin(), entries.end(),
                                        [&](const auto& e) { return e.query == *by_index; });
        ASSERT_NE(entry, entries.end());
        EXPECT_EQ(viz::pickScore(rule, *entry), viz::pickScore(rule, t.readQuery(*by_index)));
      }
    }
  }
  EXPECT_GT(refined, 0) << "no trace had a refined query: the test compared nothing";
}

}  // namespace
}  // namespace fdit
