// The command line a parent builds for an `fdit plan` child.
#include <gtest/gtest.h>

#include "fdit/plan_protocol/plan_request.h"

namespace fdit {
namespace {

using Args = std::vector<std::string>;

TEST(PlanRequest, TheDefaultsAreLeftOut) {
  plan_protocol::PlanRequest r;
  r.scene = "scenes/dw-r4.yaml";
  EXPECT_EQ(plan_protocol::planArguments(r),
            (Args{"plan", "--scene", "scenes/dw-r4.yaml", "--planner", "fdit", "--seed", "1"}));
}

TEST(PlanRequest, EveryOptionInItsPlaceAndRealsReadBackExactly) {
  plan_protocol::PlanRequest r;
  r.scene = "s.yaml";
  r.instance = 3;
  r.planner = "eit";
  r.seed = 7;
  r.time = 0.1 + 0.2;  // 0.30000000000000004, not "0.3"
  r.batches = 2;
  r.settings = {{"variant", "reference"}, {"use_k_nearest", "1"}};
  r.json = true;
  r.trace = "t.fdtrace";
  r.trace_detail = "summary";
  r.path = "p.txt";
  const Args args = plan_protocol::planCommand("/bin/fdit", r);
  EXPECT_EQ(args, (Args{"/bin/fdit",
                        "plan",
                        "--json",
                        "--scene",
                        "s.yaml",
                        "--instance",
                        "3",
                        "--planner",
                        "eit",
                        "--seed",
                        "7",
                        "--time",
                        "0.30000000000000004",
                        "--batches",
                        "2",
                        "--set",
                        "variant=reference",
                        "--set",
                        "use_k_nearest=1",
                        "--trace",
                        "t.fdtrace",
                        "--trace-detail",
                        "summary",
                        "--path",
                        "p.txt"}));
  EXPECT_EQ(std::stod(args[12]), 0.1 + 0.2);
}

}  // namespace
}  // namespace fdit
