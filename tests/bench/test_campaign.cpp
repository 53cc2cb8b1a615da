// Campaign files, the run list and its shards, run rows and runs files: reading, resuming
// after a cut, merging shards.

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "fdit/bench/bench_record.h"
#include "fdit/bench/campaign.h"
#include "fdit/bench/campaign_runner.h"
#include "fdit/bench/runs_file.h"
#include "fdit/common/input_error.h"
#include "fdit/common/usage_error.h"
#include "support/plan_results.h"
#include "support/scratch_folder.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

class CampaignTest : public test::ScratchFolder {
 protected:
  // A campaign file whose scene paths point into the source tree.
  std::string campaign(const std::string& body) { return write("c.yaml", "name: test\n" + body); }
  static std::string scene(const std::string& name) {
    return std::string(FDIT_SOURCE_DIR) + "/scenes/" + name + ".yaml";
  }

  // An executable stand-in for `fdit plan` with this shell script as its body.
  std::string standIn(const std::string& name, const std::string& script) {
    const std::string path = write(name, "#!/bin/sh\n" + script);
    fs::permissions(path, fs::perms::owner_all);
    return path;
  }
  // Runner options that run `fdit` with plain progress lines into `log`.
  static bench::RunnerOptions standInOptions(const std::string& fdit, unsigned jobs,
                                             std::ostringstream& log) {
    bench::RunnerOptions o;
    o.fdit = fdit;
    o.jobs = jobs;
    o.log = &log;
    o.progress = bench::ProgressStyle::kLines;
    return o;
  }

  // The InputError a campaign file gives, as "line:column: message".
  std::string error(const std::string& body) {
    try {
      bench::loadCampaignFile(campaign(body));
    } catch (const InputError& e) {
      return std::to_string(e.where().line) + ":" + std::to_string(e.where().column) + ": " +
             e.message();
    }
    return "(read)";
  }
};

TEST_F(CampaignTest, ReadsProblemsPlannersAndRunCounts) {
  const auto c = bench::loadCampaignFile(
      campaign("runs: 4\ntime_scale: 0.5\nbatches: 3\nproblems:\n  - " + scene("dw-r4") +
               "\n  - {scene: " + scene("rr-r4") +
               ", name: rr4, time_limit: 2, runs: 2}\n"
               "planners:\n  - eit\n  - fdit-r=fdit:use_k_nearest=0\n"
               "  - {label: off, planner: fdit, parameters: {force: 0, max_steps: 0}, runs: 3}\n"));
  ASSERT_EQ(c.problems.size(), 2u);
  EXPECT_EQ(c.problems[0].name, "dw-r4");
  EXPECT_DOUBLE_EQ(c.problems[0].time_limit, 0.15);  // the scene's 0.3 s, scaled
  EXPECT_EQ(c.problems[1].name, "rr4");
  EXPECT_DOUBLE_EQ(c.problems[1].time_limit, 1.0);
  EXPECT_EQ(c.problems[1].instance_count, 10);
  ASSERT_EQ(c.planners.size(), 3u);
  EXPECT_EQ(c.planners[1].spec.label, "fdit-r");
  EXPECT_EQ(c.planners[2].spec.parameters,
            (std::vector<std::pair<std::string, std::string>>{{"force", "0"}, {"max_steps", "0"}}));
  EXPECT_EQ(c.batches, 3u);
  // A problem's count beats a planner's, which beats the campaign's.
  EXPECT_EQ(c.runsOf(0, 0), 4);
  EXPECT_EQ(c.runsOf(0, 2), 3);
  EXPECT_EQ(c.runsOf(1, 2), 2);
}

TEST_F(CampaignTest, MistakesNameTheLine) {
  const std::string problems = "problems: [" + scene("dw-r4") + "]\n";
  EXPECT_EQ(error(problems + "planners: [eit]\ncolour: red\n").substr(0, 2), "4:");
  EXPECT_NE(error(problems + "planners: [eit]\ncolour: red\n").find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_EQ(error(problems + "planners:\n  - eit\n  - eit\n"),
            "5:5: a second planner labelled eit; give it a label");
  EXPECT_EQ(error(problems + "planners:\n  - {planner: eit, runs: 0}\n"),
            "4:26: expected runs from 1 to 1000000");
  EXPECT_NE(error(problems + "planners:\n  - 'x=eit:force'\n").find("4:5: planner spec"),
            std::string::npos);
  EXPECT_NE(error("problems: [nowhere.yaml]\nplanners: [eit]\n").find("no scene file"),
            std::string::npos);
  EXPECT_NE(error("planners: [eit]\n").find("missing 'problems'"), std::string::npos);
  // A tagged empty key is no name (the fuzz target's finding in fuzz/regressions/recipe).
  EXPECT_NE(error(problems + "planners:\n  - {planner: eit, parameters: {!k: [1, 2]}}\n")
                .find("expected a plain key in parameters, got a list of 2"),
            std::string::npos);
  EXPECT_EQ(error(problems + "planners: [eit]\nreport: {baselines: [eik]}\n"),
            "4:22: no planner labelled 'eik' in this campaign");
  // Issue 12: a short file must not ask for a run list that fills the memory.
  EXPECT_EQ(error("runs: 1000000\n" + problems + "planners: [eit, fdit]\n"),
            "1:1: the campaign lists 2000000 runs (problems x planners x runs), above the limit "
            "of 1000000 runs of one campaign; lower runs or split it");
  EXPECT_NE(error("problems: [/dev/zero]\nplanners: [eit]\n").find("no scene file /dev/zero"),
            std::string::npos);
}

// Issue 22, findings 5 and 6: what decides a campaign's memory and time is checked when it is
// read, with the key and the limit: a time scale past the flag's, a margin that overflows the
// deadline, a cost sampled a million million times, a scene path past a file name.
TEST_F(CampaignTest, WhatDecidesMemoryOrTimeIsCheckedWithItsLimit) {
  const std::string problems = "problems: [" + scene("dw-r4") + "]\nplanners: [eit]\n";
  EXPECT_EQ(error("time_scale: 1e300\n" + problems),
            "2:13: expected a time_scale of at most 1000 (as --time-scale)");
  EXPECT_EQ(error("timeout_margin: 1e12\n" + problems),
            "2:17: expected a timeout_margin of at most 1e+06 s (a longer one overflows the "
            "run's deadline)");
  EXPECT_EQ(error("progress_interval: 0.000001\nproblems:\n  - {scene: " + scene("dw-r4") +
                  ", time_limit: 1000000}\nplanners: [eit]\n"),
            "4:5: problem dw-r4: progress_interval 1e-06 s over its time limit of 1e+06 s "
            "samples a run's cost 1e+12 times, above the limit of 100000 a run; raise "
            "progress_interval to at least 10 s");
  EXPECT_EQ(error("time_scale: 1000\nproblems:\n  - {scene: " + scene("dw-r4") +
                  ", time_limit: 100000}\nplanners: [eit]\n"),
            "4:5: problem dw-r4: its time limit after the time scale is 1e+08 s, above the "
            "1e+06 s a run may take");
  // A fuzzer's find: a scene path of 300 characters threw the file system's "File name too
  // long" past every check.
  EXPECT_NE(error("problems: [" + std::string(300, 'x') + ".yaml]\nplanners: [eit]\n")
                .find("no scene file"),
            std::string::npos);
}

// Finding 6: a child that exits 2 refused its input; that is "failed" even where its time-out
// came too (the margin that overflowed made every run "timeout").
TEST(CampaignStatus, ExitCodeTwoIsFailedAndTheRestAsTheyEnded) {
  EXPECT_STREQ(bench::runStatus(2, 0, true, false), "failed");
  EXPECT_STREQ(bench::runStatus(2, 0, false, false), "failed");
  EXPECT_STREQ(bench::runStatus(0, SIGTERM, true, false), "timeout");
  EXPECT_STREQ(bench::runStatus(0, 9, false, false), "killed");
  EXPECT_STREQ(bench::runStatus(0, 11, false, false), "crashed");
  EXPECT_STREQ(bench::runStatus(0, 0, false, false), "failed");
  EXPECT_STREQ(bench::runStatus(1, 0, false, true), "failed");
  EXPECT_STREQ(bench::runStatus(0, 0, false, true), "ok");
}

TEST_F(CampaignTest, ACampaignFileIsReadUpToTheInputLimit) {
  std::string text = "name: test\n# " + std::string(5 << 20, 'x') + "\n";
  try {
    bench::loadCampaignFile(write("big.yaml", text));
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than the limit of 4 MiB"), std::string::npos)
        << e.what();
  }
}

TEST_F(CampaignTest, TheRunListIsRunMajorAndShardsPartitionIt) {
  const auto c = bench::campaignOf(
      {scene("dw-r4"), scene("rr-r4")},
      {bench::parsePlannerSpec("eit"), bench::parsePlannerSpec("fdit")}, 3, 1.0, 0);
  const auto runs = bench::runList(c);
  ASSERT_EQ(runs.size(), 12u);
  // Run 1 of every cell first: dw-r4/eit, dw-r4/fdit, rr-r4/eit, rr-r4/fdit, then run 2 …
  EXPECT_EQ(runs[0].problem, 0u);
  EXPECT_EQ(runs[1].planner, 1u);
  EXPECT_EQ(runs[2].problem, 1u);
  EXPECT_EQ(runs[4].run, 2);
  EXPECT_EQ(runs[4].seed, 2u);
  EXPECT_EQ(runs[6].instance, 2);  // RR cycles its instances
  EXPECT_EQ(runs[4].instance, 0);  // DW has none
  for (const auto& r : runs) EXPECT_EQ(r.of, 12u);

  std::multiset<std::size_t> covered;
  for (std::size_t i = 1; i <= 5; ++i) {
    const bench::Shard s = bench::parseShard(std::to_string(i) + "/5");
    for (const auto& r : runs) {
      if (s.contains(r.index)) covered.insert(r.index);
    }
  }
  EXPECT_EQ(covered.size(), runs.size());  // each run in exactly one shard
  EXPECT_EQ(std::set<std::size_t>(covered.begin(), covered.end()).size(), runs.size());
  EXPECT_THROW(bench::parseShard("0/3"), UsageError);
  EXPECT_THROW(bench::parseShard("4/3"), UsageError);
  EXPECT_THROW(bench::parseShard("2"), UsageError);
}

TEST_F(CampaignTest, RowsWithFewerRunsStayInterleavedWithTheOthers) {
  // Table I's shape: two rows of 4 runs and an ablation of 2. Within each run number and
  // problem the rows alternate (A B C, A B C, then A B), so a drift in the machine's load over
  // the campaign reaches every row alike instead of all of one row's runs.
  auto c = bench::campaignOf({scene("dw-r4"), scene("rr-r4")},
                             {bench::parsePlannerSpec("a=eit"), bench::parsePlannerSpec("b=fdit"),
                              bench::parsePlannerSpec("c=fdit:force=0")},
                             4, 1.0, 0);
  c.planners[2].runs = 2;
  const auto runs = bench::runList(c);
  ASSERT_EQ(runs.size(), 2u * (4 + 4 + 2));
  std::string order;
  for (const auto& r : runs) {
    order += std::string(1, "dr"[r.problem]) + std::string(1, "abc"[r.planner]) +
             std::to_string(r.run) + " ";
  }
  EXPECT_EQ(order,
            "da1 db1 dc1 ra1 rb1 rc1 da2 db2 dc2 ra2 rb2 rc2 "
            "da3 db3 ra3 rb3 da4 db4 ra4 rb4 ");
  for (const auto& r : runs) EXPECT_EQ(r.seed, static_cast<unsigned>(r.run));  // run N, seed N
}

TEST_F(CampaignTest, TheIdFollowsWhatDecidesTheRuns) {
  const auto specs = std::vector<bench::PlannerSpec>{bench::parsePlannerSpec("eit")};
  const auto a = bench::campaignOf({scene("dw-r4")}, specs, 3, 1.0, 0);
  EXPECT_EQ(a.id(), bench::campaignOf({scene("dw-r4")}, specs, 3, 1.0, 0).id());
  EXPECT_NE(a.id(), bench::campaignOf({scene("dw-r4")}, specs, 4, 1.0, 0).id());
  EXPECT_NE(a.id(), bench::campaignOf({scene("dw-r4")}, specs, 3, 0.5, 0).id());
  EXPECT_NE(a.id(), bench::campaignOf({scene("dw-r4")}, specs, 3, 1.0, 2).id());
  const auto b = bench::campaignOf({scene("dw-r4")},
                                   {bench::parsePlannerSpec("eit:use_k_nearest=0")}, 3, 1.0, 0);
  EXPECT_NE(a.id(), b.id());
}

TEST_F(CampaignTest, ARowCarriesTheCampaignTheRunAndItsCostOverTime) {
  auto c = bench::campaignOf({scene("dw-r4")}, {bench::parsePlannerSpec("r=eit:use_k_nearest=0")},
                             2, 1.0, 0);
  c.progress_interval = 0.1;
  const auto run = bench::runList(c)[1];
  bench::RunOutcome ok;
  ok.exit = "exit code 0";
  ok.seconds = 0.4;
  ok.date = "2024-01-02T03:04:05Z";
  const bench::Provenance where{"0.1.0", "abc", "1.5.2", "host", "cpu"};
  plan_protocol::PlanResult plan = test::solvedResult();
  plan.planner = "eit";
  plan.seed = 2;
  plan.t_init = 0.15;
  plan.c_init = 3;
  plan.c_final = 2;
  plan.solutions = {{0.15, 3}, {0.25, 2}};
  plan.progress = {{"batches", std::int64_t{4}}};
  const bench::BenchRun r = bench::benchRunFromJson(bench::campaignRow(c, run, ok, where, &plan));
  EXPECT_EQ(r.campaign_id, c.id());
  EXPECT_EQ(r.index, 1u);
  EXPECT_EQ(r.campaign_runs, 2u);
  EXPECT_EQ(r.planner, "r");
  EXPECT_EQ(r.planner_name, "eit");
  EXPECT_EQ(r.overrides,
            (std::vector<std::pair<std::string, std::string>>{{"use_k_nearest", "0"}}));
  EXPECT_EQ(r.run, 2);
  EXPECT_EQ(r.status, "ok");
  EXPECT_EQ(r.c_final, 2.0);
  EXPECT_EQ(r.states, 10u);
  EXPECT_EQ(r.progress, (std::vector<std::pair<std::string, double>>{{"batches", 4}}));
  EXPECT_EQ(r.provenance.ompl_version, "1.5.2");
  EXPECT_EQ(r.date, "2024-01-02T03:04:05Z");
  // 0.1, 0.2, 0.3: none yet, 3, 2.
  EXPECT_EQ(r.cost_interval, 0.1);
  ASSERT_EQ(r.costs.size(), 3u);
  EXPECT_TRUE(std::isinf(r.costs[0]));
  EXPECT_EQ(r.costs[1], 3);
  EXPECT_EQ(r.costs[2], 2);

  // A run that printed nothing has its status, and no result.
  bench::RunOutcome killed = ok;
  killed.status = bench::run_status::kKilled;
  killed.exit = "killed by SIGKILL";
  killed.error = "partial output";
  const auto line = bench::campaignRow(c, run, killed, where, nullptr);
  const bench::BenchRun k = bench::benchRunFromJson(line);
  EXPECT_EQ(k.status, "killed");
  EXPECT_FALSE(k.solved);
  EXPECT_FALSE(k.c_init);
  EXPECT_EQ(nlohmann::json::parse(line)["error"], "partial output");
}

TEST_F(CampaignTest, ResumingDropsALineAPowerCutLeftHalfWritten) {
  const std::string path = (dir_ / "runs.jsonl").string();
  const std::string whole = plan_protocol::encodeResultLine(test::unsolvedResult());
  {
    bench::RunsAppender out(path);
    out.append(whole);
  }
  std::ofstream(path, std::ios::app) << whole.substr(0, 30);  // cut here
  const auto plain = bench::readRunsFile(path, false);
  EXPECT_EQ(plain.runs.size(), 1u);
  EXPECT_GT(plain.dropped_bytes, 0u);
  EXPECT_GT(fs::file_size(path), whole.size() + 1);  // reading alone changes nothing
  const auto repaired = bench::readRunsFile(path, true);
  EXPECT_EQ(repaired.runs.size(), 1u);
  EXPECT_EQ(fs::file_size(path), whole.size() + 1);  // appending can go on from here
  {
    bench::RunsAppender out(path);
    out.append(whole);
  }
  EXPECT_EQ(bench::readRunsFile(path, true).runs.size(), 2u);
  // A damaged line that is not the last is an error with its line.
  write("bad.jsonl", whole + "\n{oops\n" + whole + "\n");
  try {
    bench::readRunsFile((dir_ / "bad.jsonl").string(), true);
    FAIL() << "read a damaged file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
  }
}

TEST_F(CampaignTest, MergingJoinsShardsAndRejectsOverlapsAndOtherCampaigns) {
  const auto c = bench::campaignOf({scene("dw-r4")}, {bench::parsePlannerSpec("eit")}, 4, 1.0, 0);
  const auto other =
      bench::campaignOf({scene("dw-r4")}, {bench::parsePlannerSpec("fdit")}, 4, 1.0, 0);
  const auto runs = bench::runList(c);
  bench::RunOutcome end;
  const bench::Provenance where;
  auto row = [&](const bench::Campaign& campaign, std::size_t i) {
    const plan_protocol::PlanResult result = test::unsolvedResult();
    return bench::campaignRow(campaign, bench::runList(campaign)[i], end, where, &result);
  };
  const std::string a = write("a.jsonl", row(c, 2) + "\n" + row(c, 0) + "\n");
  const std::string b = write("b.jsonl", row(c, 1) + "\n");
  const auto merged = bench::mergeRunsFiles({a, b});
  ASSERT_EQ(merged.runs.size(), 3u);
  EXPECT_EQ(*merged.runs[0].index, 0u);  // in run-list order
  EXPECT_EQ(*merged.runs[2].index, 2u);
  EXPECT_EQ(merged.expected, 4u);
  EXPECT_EQ(merged.missing, std::vector<std::size_t>{3});

  const std::string overlap = write("o.jsonl", row(c, 3) + "\n" + row(c, 0) + "\n");
  try {
    bench::mergeRunsFiles({a, overlap});
    FAIL() << "merged overlapping shards";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, overlap);
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(e.message().find("is also run 2 of " + a), std::string::npos) << e.message();
  }
  const std::string foreign = write("f.jsonl", row(other, 1) + "\n");
  try {
    bench::mergeRunsFiles({a, foreign});
    FAIL() << "merged two campaigns";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, foreign);
    EXPECT_NE(e.message().find("but " + a + " holds campaign"), std::string::npos) << e.message();
  }
}

// Off a terminal, a plain line every period while runs go (not only as they end), and the
// last one once. The runs are a stand-in for `fdit plan` that takes 0.8 s and solves nothing.
TEST_F(CampaignTest, PlainProgressLinesComeEveryPeriodWhileLongRunsGo) {
  const std::string fake =
      standIn("slow-plan.sh", "sleep 0.8\necho '" +
                                  plan_protocol::encodeResultLine(test::unsolvedResult()) + "'\n");
  const auto c = bench::loadCampaignFile(
      campaign("runs: 2\nproblems: [" + scene("dw-r4") + "]\nplanners: [eit]\n"));
  std::ostringstream log;
  bench::RunnerOptions o = standInOptions(fake, 1, log);
  o.line_period = 0.2;
  const bench::CampaignOutcome outcome = bench::runCampaign(c, o);
  EXPECT_EQ(outcome.ran, 2u);
  EXPECT_EQ(outcome.failed, 0u) << log.str();
  int during_first = 0, done = 0;
  std::istringstream lines(log.str());
  for (std::string line; std::getline(lines, line);) {
    during_first += line.find(" 0/2 runs") != std::string::npos ? 1 : 0;
    done += line.find("done") != std::string::npos ? 1 : 0;
  }
  EXPECT_GE(during_first, 2) << log.str();  // about 4 in the first 0.8 s
  EXPECT_EQ(done, 1) << log.str();
}

// Finding 6 end to end, with stand-ins for `fdit plan`: one that prints its result line and
// then exits 2 (fdit's refusal of its input), and one that outlives its deadline and exits 2
// when the runner's SIGTERM comes (what the overflowing margin made "timeout"). Both are
// "failed", and counted. The deadline (2 s) leaves the shell time to set its trap first on a
// loaded machine or under the sanitizers; a signal before the trap would read "timeout".
TEST_F(CampaignTest, ARunWhoseProgramExitsTwoIsRecordedFailed) {
  const std::string result = plan_protocol::encodeResultLine(test::unsolvedResult());
  const std::string refusing =
      standIn("refusing-plan.sh", "echo '" + result + "'\necho 'fdit: refused' >&2\nexit 2\n");
  const std::string late = standIn(
      "late-plan.sh", "trap 'kill $!; echo \"" + result + "\"; exit 2' TERM\nsleep 20 &\nwait\n");
  for (const std::string& fake : {refusing, late}) {
    const auto c = bench::loadCampaignFile(
        campaign("runs: 2\ntimeout_margin: 1\nproblems:\n  - {scene: " + scene("dw-r4") +
                 ", time_limit: 1}\nplanners: [eit]\n"));
    std::ostringstream log;
    const bench::CampaignOutcome outcome = bench::runCampaign(c, standInOptions(fake, 2, log));
    EXPECT_EQ(outcome.ran, 2u) << fake;
    EXPECT_EQ(outcome.failed, 2u) << fake << "\n" << log.str();
    ASSERT_EQ(outcome.runs.size(), 2u) << fake;
    for (const bench::BenchRun& run : outcome.runs) EXPECT_EQ(run.status, "failed") << fake;
  }
}

TEST(CampaignProgress, TheLineSaysHowFarAndHowLong) {
  EXPECT_EQ(bench::progressText(5, 20, 1, 75, 225, 10),
            "[##--------]  25 %  5/20 runs  1 failed  1:15 gone  ETA 3:45");
  EXPECT_EQ(bench::progressText(20, 20, 0, 3725, 0, 0), "100 %  20/20 runs  1:02:05 gone  done");
}

}  // namespace
}  // namespace fdit
