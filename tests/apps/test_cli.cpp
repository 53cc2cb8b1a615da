#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fdit/plan_protocol/plan_request.h"
#include "fdit/plan_protocol/plan_result.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

class Cli : public test::ScratchFolder {
 protected:
};

// Bounded in batches, not seconds: AIT* at the scene's 0.3 s found no path on a loaded machine
// (ctest under nice, load 14), so the run is FDIT*'s deterministic one, solved on any machine.
TEST_F(Cli, PlanPrintsASolvedResult) {
  const auto r = runCommand(
      fditCommand("plan --scene scenes/dw-r4.yaml --planner fdit --seed 1 --batches 3 --time 60"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("solved          yes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("c_init"), std::string::npos);
}

TEST_F(Cli, PlanJsonHasTheDocumentedFields) {
  const std::string path = (dir_ / "path.txt").string();
  const auto r =
      runCommand(fditCommand("plan --scene scenes/corridor-2d.yaml --planner rrtconnect "
                             "--seed 3 --json --path " +
                             path));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["planner"], "rrtconnect");
  EXPECT_EQ(j["seed"], 3);
  EXPECT_TRUE(j["solved"].get<bool>());
  EXPECT_TRUE(j["t_init"].is_number());
  EXPECT_TRUE(j["c_init"].is_number());
  EXPECT_TRUE(j["c_final"].is_number());
  EXPECT_TRUE(j["parameters"]["range"].is_number()) << j["parameters"];  // every one
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first.substr(0, 3), "0.1");  // the path starts at the start state
}

// The protocol's two halves meet: the argv a parent builds is one fdit plan takes, and the line
// it answers with reads strictly as what was asked.
TEST_F(Cli, PlanAnswersAProtocolRequestWithAResultLineThatReads) {
  plan_protocol::PlanRequest request;
  request.json = true;
  request.scene = "scenes/dw-r4.yaml";
  request.planner = "eit";
  request.seed = 5;
  request.batches = 2;
  request.time = 60;
  request.settings = {{"samples_per_batch", "50"}, {"rewire_factor", "1.5"}};
  std::string command;
  for (const std::string& word : plan_protocol::planCommand(FDIT_BINARY, request)) {
    command += "'" + word + "' ";
  }
  const auto r = runCommand(command + "2>/dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto result = plan_protocol::decodeResultLine(r.output.substr(0, r.output.find('\n')));
  EXPECT_EQ(result.planner, "eit");
  EXPECT_EQ(result.seed, 5u);
  EXPECT_EQ(result.time_limit, 60);
  const auto value = [&](const std::string& name) {
    for (const auto& [k, v] : result.parameters) {
      if (k == name) return v;
    }
    return std::string("(none)");
  };
  EXPECT_EQ(value("samples_per_batch"), "50");
  EXPECT_EQ(value("rewire_factor"), "1.5");
  EXPECT_EQ(value("max_batches"), "2");
}

TEST_F(Cli, AnUnsolvedRunWithPathPrintsItsResultSaysNoPathWasWrittenAndExits1) {
  const std::string path = (dir_ / "path.txt").string();
  const std::string unsolved =
      "plan --scene scenes/dw-r2.yaml --planner fdit --seed 1 --batches 1 "
      "--set samples_per_batch=10 --path " +
      path;
  auto r = runCommand(fditCommand(unsolved));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("solved          no"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fdit: no solution, so no path was written to " + path),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path));
  r = runCommand(fditCommand(unsolved + " --json"));  // the JSON line, then the message
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_FALSE(
      nlohmann::json::parse(r.output.substr(0, r.output.find('\n')))["solved"].get<bool>());
}

// The plan summary counts a robot world's bodies as `scene check` does, not R^n boxes (none).
TEST_F(Cli, PlanSummaryCountsARobotWorldsBoxes) {
  const auto r = runCommand(
      fditCommand("plan --scene scenes/darko-shelf.yaml --planner fdit --seed 1 --batches 1 "
                  "--set samples_per_batch=5"));
  EXPECT_NE(r.output.find("darko-shelf (8-D, robot, 16 world boxes)"), std::string::npos)
      << r.output;
}

TEST_F(Cli, PlanJsonListsEverySolutionImprovement) {
  const auto r = runCommand(
      fditCommand("plan --scene scenes/dw-r4.yaml --planner fdit --seed 2 --time 0.3 --json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  const auto& s = j["solutions"];
  ASSERT_TRUE(s.is_array());
  ASSERT_GE(s.size(), 2u) << r.output;  // FDIT* improves on its first solution in 0.3 s
  EXPECT_DOUBLE_EQ(s[0][0].get<double>(), j["t_init"].get<double>());
  EXPECT_DOUBLE_EQ(s[0][1].get<double>(), j["c_init"].get<double>());
  EXPECT_DOUBLE_EQ(s.back()[1].get<double>(), j["c_final"].get<double>());
  for (std::size_t i = 1; i < s.size(); ++i) {
    EXPECT_GT(s[i][0].get<double>(), s[i - 1][0].get<double>());  // later
    EXPECT_LT(s[i][1].get<double>(), s[i - 1][1].get<double>());  // and better
  }
  // The planner's own counters are numbers, its parameters every value it ran with.
  EXPECT_TRUE(j["progress"]["batches"].is_number_integer()) << j["progress"];
  EXPECT_NEAR(j["progress"]["best cost"].get<double>(), j["c_final"].get<double>(), 1e-6);
  EXPECT_EQ(j["parameters"]["neighbours"], "elliptical");
  EXPECT_EQ(j["parameters"]["samples_per_batch"], 200);       // numbers as numbers
  EXPECT_EQ(j["parameters"]["suboptimality_factor"], "inf");  // JSON has no number for it
}

TEST_F(Cli, BenchWritesRunsTableAndPlotsAndRedrawsThemFromItsRuns) {
  if (!kBuildDraws) GTEST_SKIP() << "--plots draws; this build has no drawing commands";
  const std::string runs = (dir_ / "runs.jsonl").string(), plots = (dir_ / "plots").string();
  const auto made = runCommand(fditCommand(
      "bench --scene scenes/dw-r4.yaml --planner eit --planner fdit --runs 3 -j 2 --out " + runs +
      " --plots " + plots));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  EXPECT_NE(made.output.find("| dw-r4 | eit | 3/3 |"), std::string::npos) << made.output;
  EXPECT_NE(made.output.find("fig6-dw-r4.png"), std::string::npos) << made.output;
  EXPECT_TRUE(fs::is_regular_file(fs::path(plots) / "fig6-dw-r4.svg"));

  // The same table again from the runs file, without planning.
  fs::remove_all(plots);
  const auto again = runCommand(fditCommand("bench --from " + runs + " --plots " + plots));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const auto table = [](const std::string& out) { return out.substr(out.find("| problem")); };
  EXPECT_EQ(table(again.output).substr(0, table(again.output).find("\n" + plots)),
            table(made.output).substr(0, table(made.output).find("\n" + plots)));
  EXPECT_TRUE(fs::is_regular_file(fs::path(plots) / "fig6-dw-r4.png"));

  // A damaged line is named by file and line.
  const std::string bad =
      write("bad.jsonl", "{\"scene\": \"dw-r4\", \"planner\": \"eit\", \"seed\": 1}\n");
  const auto refused = runCommand(fditCommand("bench --from " + bad));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find(bad + ":1"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("no field 'instance'"), std::string::npos) << refused.output;
}

struct BadRun {
  const char* name;
  std::string args;
  const char* expected;
};

void PrintTo(const BadRun& c, std::ostream* os) {
  *os << c.name;
}

class CliBadInput : public Cli, public ::testing::WithParamInterface<BadRun> {};

// Bad input: one message naming what is wrong, exit code 2, and no output file left behind.
TEST_P(CliBadInput, ExitsWithCode2AndLeavesNoFiles) {
  const std::string bad_scene = write("bad.yaml",
                                      "dimension: 2\nbounds: [0, 1]\nstart: [0.1, 0.1]\n"
                                      "goal: {state: [0.9]}\n");
  std::string args = GetParam().args;
  const std::string out = (dir_ / "out.txt").string();
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"BAD", bad_scene}, {"OUT", out}}) {
    for (auto at = args.find(key); at != std::string::npos; at = args.find(key))
      args.replace(at, key.size(), value);
  }
  const std::size_t before = entries();
  const auto r = runCommand(fditCommand(args));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().expected), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  EXPECT_EQ(entries(), before);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(
        BadRun{"missing_file", "plan --scene nothing-here.yaml --path OUT",
               "nothing-here.yaml: cannot read"},
        BadRun{"bad_scene", "plan --scene BAD --path OUT", "bad.yaml:4:"},
        BadRun{"unknown_planner", "plan --scene scenes/dw-r4.yaml --planner rrt-sharp --path OUT",
               "unknown planner 'rrt-sharp'"},
        BadRun{"unknown_parameter",
               "plan --scene scenes/dw-r4.yaml --planner bitstar --set colour=red --path OUT",
               "unknown parameter 'colour'"},
        BadRun{"bad_parameter_value",
               "plan --scene scenes/dw-r4.yaml --planner bitstar --set samples_per_batch=many "
               "--path OUT",
               "samples_per_batch: expected a whole number from 1 to 1000000, got 'many'"},
        BadRun{"baseline_nan_real",
               "plan --scene scenes/dw-r4.yaml --planner bitstar --set rewire_factor=nan "
               "--path OUT",
               "rewire_factor: expected a number in [1, 3], got 'nan'"},
        BadRun{"baseline_flag_two",
               "plan --scene scenes/dw-r4.yaml --planner aitstar --set use_k_nearest=2 --path OUT",
               "use_k_nearest: expected 1, 0, true or false, got '2'"},
        BadRun{"baseline_negative_count",
               "plan --scene scenes/dw-r4.yaml --planner abitstar --set samples_per_batch=-5 "
               "--path OUT",
               "samples_per_batch: expected a whole number from 1 to 1000000, got '-5'"},
        BadRun{"baseline_real_range",
               "plan --scene scenes/dw-r4.yaml --planner informed-rrtstar --set goal_bias=1.5 "
               "--path OUT",
               "goal_bias: expected a number in [0, 1], got '1.5'"},
        BadRun{"time_nan", "plan --scene scenes/dw-r4.yaml --time nan --path OUT",
               "--time: expected a number in (0, 1e+06], got 'nan'"},
        BadRun{"seed_zero", "plan --scene scenes/dw-r4.yaml --seed 0 --path OUT",
               "--seed: expected a whole number from 1 to 4294967295, got '0'"},
        BadRun{"batches_real", "plan --scene scenes/dw-r4.yaml --batches 1e3 --path OUT",
               "--batches: expected a whole number"},
        BadRun{"range_in_short_words", "plan --scene scenes/dw-r4.yaml --instance -1 --path OUT",
               "--instance: expected a whole number from 1 to 2147483647, got '-1'"},
        BadRun{"query_negative", "trace query BAD --query -1",
               "--query: expected a whole number from 0 to 18446744073709551615, got '-1'"},
        BadRun{"negative_count",
               "plan --scene scenes/dw-r4.yaml --planner fdit --set max_steps=-1 --path OUT",
               "max_steps: expected a whole number from 0 to 100, got '-1'"},
        BadRun{"count_too_large",
               "plan --scene scenes/dw-r4.yaml --planner fdit --set max_steps=1000000 --path OUT",
               "max_steps: expected a whole number from 0 to 100, got '1000000'"},
        BadRun{
            "count_as_real",
            "plan --scene scenes/dw-r4.yaml --planner fdit --set samples_per_batch=1e9 --path OUT",
            "samples_per_batch: expected a whole number"},
        BadRun{"nan_real",
               "plan --scene scenes/dw-r4.yaml --planner fdit --set phi_max=nan --path OUT",
               "phi_max: expected a number >= 0, got 'nan'"},
        BadRun{"flag_two",
               "plan --scene scenes/dw-r4.yaml --planner fdit --set use_k_nearest=2 --path OUT",
               "use_k_nearest: expected 1, 0, true or false, got '2'"},
        BadRun{"unknown_choice",
               "plan --scene scenes/dw-r4.yaml --planner fdit --set variant=papr --path OUT",
               "variant: expected one of paper, reference, got 'papr'"},
        BadRun{"malformed_set", "plan --scene scenes/dw-r4.yaml --set colour --path OUT",
               "--set expects name=value"},
        BadRun{"bad_instance", "plan --scene scenes/rr-r4.yaml --instance 12 --path OUT",
               "outside this scene's instances 1..10"},
        BadRun{"check_bad_scene", "scene check BAD", "bad.yaml:4:"},
        // bench builds every planner spec before its first run.
        BadRun{"bench_unknown_planner",
               "bench --scene scenes/dw-r4.yaml --planner eit --planner xx --out OUT",
               "planner spec 'xx': unknown planner 'xx'"},
        BadRun{"bench_unknown_parameter",
               "bench --scene scenes/dw-r4.yaml --planner k=fdit:force=0,colour=red --out OUT",
               "planner spec 'k': unknown parameter 'colour'"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST_F(Cli, SceneCheckSummarisesAScene) {
  const auto r = runCommand(fditCommand("scene check scenes/rr-r16.yaml --instance 2"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("dimension      16"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("boxes          35"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("instance       2 of 10"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("free fraction"), std::string::npos) << r.output;
}

TEST_F(Cli, SceneCheckCountsARobotWorldsBodies) {
  const auto r = runCommand(fditCommand("scene check scenes/darko-shelf.yaml --samples 200"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("boxes          0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("robot          "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": 8 joints, "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("world boxes    16"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("carried box    small container 0.3 x 0.2 x 0.147 m on panda_tcp"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace fdit
