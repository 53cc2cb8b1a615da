// `fdit bench` with campaign files, as a user runs it: a run killed mid-way is recorded and the
// campaign goes on, a run past its hard time-out likewise, an interrupted campaign resumes
// without losing or repeating a run, and shards merged equal one process.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "fdit/bench/ompl_log.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

extern char** environ;

namespace fdit {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class BenchCli : public test::ScratchFolder {
 protected:
  // A campaign file on scenes of the source tree.
  std::string campaign(const std::string& name, const std::string& body) {
    return write(name + ".yaml", "name: " + name + "\n" + body);
  }
  static std::string scene(const std::string& name) {
    return std::string(FDIT_SOURCE_DIR) + "/scenes/" + name + ".yaml";
  }

  static std::vector<nlohmann::json> rows(const std::string& file) {
    std::vector<nlohmann::json> out;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty()) out.push_back(nlohmann::json::parse(line));
    }
    return out;
  }
  static std::size_t lines(const std::string& file) {
    std::ifstream in(file);
    std::size_t n = 0;
    std::string line;
    while (std::getline(in, line)) n += line.empty() ? 0 : 1;
    return n;
  }

  // Starts fdit with `args` in a process group of its own (as a shell starts a job), its output
  // into `log`.
  static pid_t start(const std::vector<std::string>& args, const std::string& log) {
    std::vector<std::string> argv = {FDIT_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> raw;
    for (auto& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
    pid_t pid = -1;
    const int error = posix_spawn(&pid, raw[0], &actions, &attr, raw.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    return error == 0 ? pid : -1;
  }
  static int waitFor(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  // A child of `parent` whose command line holds `word`, or -1.
  static pid_t childRunning(pid_t parent, const std::string& word) {
    for (const auto& entry : fs::directory_iterator("/proc")) {
      const std::string name = entry.path().filename().string();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      std::ifstream stat(entry.path() / "stat");
      std::string line;
      std::getline(stat, line);
      const auto close = line.rfind(')');
      if (close == std::string::npos) continue;
      std::istringstream rest(line.substr(close + 2));
      char state;
      pid_t ppid = 0;
      rest >> state >> ppid;
      if (ppid != parent) continue;
      std::ifstream cmdline(entry.path() / "cmdline");
      std::string args((std::istreambuf_iterator<char>(cmdline)), std::istreambuf_iterator<char>());
      if (args.find(word) != std::string::npos) return static_cast<pid_t>(std::stol(name));
    }
    return -1;
  }
  static std::string readAll(const std::string& file) {
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
};

// A runs file is read only up to FDIT_MAX_RUNS_BYTES (1 GiB): past it, one line that says the
// limit and the variable, exit 2.
TEST_F(BenchCli, ARunsFilePastItsLimitIsOneLineNamingTheVariable) {
  const std::string runs = write("runs.jsonl", std::string(200, ' ') + "\n");
  const auto r = runCommand("FDIT_MAX_RUNS_BYTES=100 " + fditCommand("bench --from " + runs));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "fdit: error: " + runs +
                          ": the runs file is larger than the limit of 100 bytes for a benchmark "
                          "runs file or OMPL log (FDIT_MAX_RUNS_BYTES=<bytes> raises it)\n");
}

// `--resume --runs N` with N above the file's count extends the campaign: the runs made keep their
// results under the new id; fewer runs, or another campaign, are refused saying why.
TEST_F(BenchCli, ResumingWithMoreRunsExtendsTheCampaignAndSaysWhatChanged) {
  const std::string c = campaign(
      "grow", "runs: 1\nbatches: 1\nproblems: [" + scene("dw-r4") + "]\nplanners: [eit, fdit]\n");
  const std::string runs = file("grow.jsonl");
  const auto first = runCommand(fditCommand("bench " + c + " --progress lines --out " + runs));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const auto before = rows(runs);
  ASSERT_EQ(before.size(), 2u);

  const auto more =
      runCommand(fditCommand("bench " + c + " --runs 3 --resume --progress lines --out " + runs));
  ASSERT_EQ(more.exit_code, 0) << more.output;
  EXPECT_NE(more.output.find("holds 2 runs of campaign grow (1 per problem and planner, id " +
                             before[0]["campaign_id"].get<std::string>() +
                             "); --runs 3 extends it to 6 runs"),
            std::string::npos)
      << more.output;
  EXPECT_NE(more.output.find("4 runs of campaign grow (2 already done)"), std::string::npos)
      << more.output;
  const auto after = rows(runs);
  ASSERT_EQ(after.size(), 6u);
  std::set<std::size_t> indices;
  for (const auto& row : after) {
    EXPECT_EQ(row["campaign_id"], after[0]["campaign_id"]);
    EXPECT_EQ(row["campaign_runs"], 6);
    indices.insert(row["index"].get<std::size_t>());
  }
  EXPECT_EQ(indices, (std::set<std::size_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_NE(after[0]["campaign_id"], before[0]["campaign_id"]);
  for (std::size_t i = 0; i < before.size(); ++i) {  // the runs made before, as they were
    for (const char* field : {"label", "run", "index", "c_init", "solutions", "date"}) {
      EXPECT_EQ(after[i][field], before[i][field]) << field;
    }
  }

  const auto fewer = runCommand(fditCommand("bench " + c + " --runs 2 --resume --out " + runs));
  EXPECT_EQ(fewer.exit_code, 2) << fewer.output;
  EXPECT_NE(fewer.output.find("with 3 runs per problem and planner; --runs 2 asks for fewer"),
            std::string::npos)
      << fewer.output;
  const auto other =
      runCommand(fditCommand("bench " + c + " --runs 3 --batches 2 --resume --out " + runs));
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find(": its runs stop after 1 batches, this campaign's after 2; --resume "
                              "continues the same campaign only, or one with more --runs"),
            std::string::npos)
      << other.output;
  EXPECT_EQ(rows(runs).size(), 6u);  // refusals change nothing
}

TEST_F(BenchCli, ARunKilledMidWayIsRecordedAndTheCampaignGoesOn) {
  // Runs of 2 s, two at once: time enough to kill one from outside.
  const std::string c = campaign("killed", "runs: 4\nproblems:\n  - {scene: " + scene("dw-r4") +
                                               ", time_limit: 2}\nplanners: [eit]\n");
  const std::string runs = file("runs.jsonl"), log = file("log.txt");
  const pid_t bench = start({"bench", c, "-j", "2", "--out", runs}, log);
  ASSERT_GT(bench, 0);
  pid_t victim = -1;
  for (int i = 0; i < 400 && victim < 0; ++i) {
    std::this_thread::sleep_for(10ms);
    victim = childRunning(bench, "plan");
  }
  ASSERT_GT(victim, 0) << readAll(log);
  std::this_thread::sleep_for(300ms);  // mid-way through its run
  kill(victim, SIGKILL);
  EXPECT_EQ(waitFor(bench), 0) << readAll(log);
  const auto r = rows(runs);
  ASSERT_EQ(r.size(), 4u) << readAll(log);
  int killed = 0;
  for (const auto& row : r) {
    if (row["status"] == "killed") {
      ++killed;
      EXPECT_EQ(row["exit"], "killed by SIGKILL");
      EXPECT_FALSE(row["solved"].get<bool>());
    } else {
      EXPECT_EQ(row["status"], "ok") << row.dump();
      EXPECT_TRUE(row["solved"].get<bool>());
    }
  }
  EXPECT_EQ(killed, 1);
  const std::string out = readAll(log);
  EXPECT_NE(out.find("killed by SIGKILL; recorded as killed, going on"), std::string::npos) << out;
  EXPECT_NE(out.find("| dw-r4 | eit | 3/4 |"), std::string::npos) << out;
  EXPECT_NE(out.find("1 killed"), std::string::npos) << out;
}

TEST_F(BenchCli, ARunPastItsLimitAndMarginIsStoppedAndRecorded) {
  // No margin: no run ends before its hard time-out, which stops it.
  const std::string c =
      campaign("late", "runs: 2\ntimeout_margin: 0\nproblems:\n  - {scene: " + scene("dw-r4") +
                           ", time_limit: 0.5}\nplanners: [eit]\n");
  const std::string runs = file("runs.jsonl");
  const auto r = runCommand(fditCommand("bench " + c + " -j 2 --out " + runs));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rs = rows(runs);
  ASSERT_EQ(rs.size(), 2u);
  for (const auto& row : rs) {
    EXPECT_EQ(row["status"], "timeout") << row.dump();
    EXPECT_NE(row["exit"].get<std::string>().find("timed out after"), std::string::npos)
        << row.dump();
    EXPECT_GE(row["seconds"].get<double>(), 0.5);  // the reaping may come later, under load
  }
  EXPECT_NE(r.output.find("| dw-r4 | eit | 0/2 |"), std::string::npos) << r.output;
}

TEST_F(BenchCli, AnInterruptedCampaignResumesWithoutLosingOrRepeatingARun) {
  const std::string c =
      campaign("resume", "runs: 6\nproblems: [" + scene("dw-r4") + "]\nplanners: [eit, fdit]\n");
  const std::string runs = file("runs.jsonl"), log = file("log.txt");
  const pid_t bench = start({"bench", c, "-j", "2", "--out", runs}, log);
  ASSERT_GT(bench, 0);
  for (int i = 0; i < 1000 && lines(runs) < 3; ++i) std::this_thread::sleep_for(10ms);
  ASSERT_GE(lines(runs), 3u) << readAll(log);
  kill(-bench, SIGINT);  // Ctrl-C at a terminal: the whole job
  EXPECT_EQ(waitFor(bench), 130) << readAll(log);
  const std::string said = readAll(log);
  EXPECT_NE(said.find("interrupted (SIGINT)"), std::string::npos) << said;
  EXPECT_NE(said.find("--resume makes the rest"), std::string::npos) << said;
  const std::size_t before = lines(runs);
  ASSERT_LT(before, 12u) << said;
  for (const auto& row : rows(runs)) EXPECT_EQ(row["status"], "ok") << row.dump();

  const auto again = runCommand(fditCommand("bench " + c + " -j 2 --out " + runs));
  EXPECT_EQ(again.exit_code, 2) << again.output;  // never appends without --resume
  EXPECT_NE(again.output.find("already holds runs; --resume"), std::string::npos);

  const auto resumed = runCommand(fditCommand("bench " + c + " -j 2 --resume --out " + runs));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(std::to_string(12 - before) + " runs of campaign resume (" +
                                std::to_string(before) + " already done)"),
            std::string::npos)
      << resumed.output;
  std::set<std::size_t> indices;
  for (const auto& row : rows(runs)) indices.insert(row["index"].get<std::size_t>());
  EXPECT_EQ(lines(runs), 12u);
  EXPECT_EQ(indices.size(), 12u);  // every run once
  EXPECT_EQ(*indices.rbegin(), 11u);

  // A campaign file that is not that campaign is not resumed into it, and the refusal says why.
  const std::string other =
      campaign("resume", "runs: 6\nproblems: [" + scene("dw-r4") +
                             "]\nplanners: [eit, fdit-r=fdit:use_k_nearest=0]\n");
  const auto refused = runCommand(fditCommand("bench " + other + " --resume --out " + runs));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find(runs + ":1: a run of campaign resume"), std::string::npos)
      << refused.output;
  EXPECT_NE(refused.output.find(": its planner spec fdit is not in this one; --resume"),
            std::string::npos)
      << refused.output;
}

// The table without its t_init column, the one clock in it.
std::string withoutTimes(const std::string& output) {
  std::istringstream in(output.substr(output.find("| problem")));
  std::string line, out;
  while (std::getline(in, line) && line.rfind("|", 0) == 0) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    std::string cell;
    while (std::getline(row, cell, '|')) cells.push_back(cell);
    cells.erase(cells.begin() + 4);  // "", problem, planner, success, t_init, …
    for (const auto& c : cells) out += c + "|";
    out += "\n";
  }
  return out;
}

TEST_F(BenchCli, ShardsMergedEqualOneProcessInTheRepeatableMode) {
  const std::string c =
      campaign("shards", "runs: 3\nbatches: 2\nproblems: [" + scene("dw-r4") + ", " +
                             scene("rr-r4") + "]\nplanners: [eit, fdit]\n");
  const auto whole = runCommand(fditCommand("bench " + c + " -j 2 --out " + file("whole.jsonl")));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  std::string shards;
  for (int i = 1; i <= 3; ++i) {
    const std::string out = file("shard-" + std::to_string(i) + ".jsonl");
    const auto r = runCommand(
        fditCommand("bench " + c + " -j 2 --shard " + std::to_string(i) + "/3 --out " + out));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(lines(out), 4u);  // 12 runs in 3 slices
    shards += " " + out;
  }
  const auto merged =
      runCommand(fditCommand("bench merge" + shards + " --out " + file("merged.jsonl")));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_EQ(withoutTimes(merged.output), withoutTimes(whole.output)) << merged.output;
  EXPECT_EQ(lines(file("merged.jsonl")), 12u);
  const auto from = runCommand(fditCommand("bench --from" + shards));
  EXPECT_EQ(withoutTimes(from.output), withoutTimes(whole.output)) << from.output;

  // A shard given twice overlaps itself; another campaign's runs do not join.
  const auto twice = runCommand(fditCommand("bench merge" + shards + " " + file("shard-2.jsonl")));
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("shards must not overlap"), std::string::npos) << twice.output;
  const auto mixed =
      runCommand(fditCommand("bench merge " + file("shard-1.jsonl") + " " + file("whole.jsonl")));
  EXPECT_EQ(mixed.exit_code, 2);  // the same campaign, so these overlap too
  const std::string other = campaign(
      "other", "runs: 1\nbatches: 2\nproblems: [" + scene("dw-r4") + "]\nplanners: [eit]\n");
  ASSERT_EQ(runCommand(fditCommand("bench " + other + " --out " + file("other.jsonl"))).exit_code,
            0);
  const auto foreign =
      runCommand(fditCommand("bench merge " + file("shard-1.jsonl") + " " + file("other.jsonl")));
  EXPECT_EQ(foreign.exit_code, 2) << foreign.output;
  EXPECT_NE(foreign.output.find("a run of campaign other"), std::string::npos) << foreign.output;
}

TEST_F(BenchCli, TheReportComesFromTheRunsWithTheCampaignsSettings) {
  const std::string c = campaign(
      "report", "runs: 2\nbatches: 2\nproblems: [" + scene("dw-r4") +
                    "]\nplanners: [eit, eit-r=eit:use_k_nearest=0, {label: f, planner: fdit, "
                    "runs: 1}]\nreport: {title: Tiny table, baselines: [eit]}\n");
  const std::string runs = file("report.jsonl");
  const auto made =
      runCommand(fditCommand("bench " + c + " --out " + runs + " --report " + file("a.md")));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const auto again =
      runCommand(fditCommand("bench " + c + " --from " + runs + " --report " + file("b.md")));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  auto text = [](const std::string& file) {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string md = text(file("b.md"));
  EXPECT_EQ(md, text(file("a.md")));  // made while running, or from the runs: the same
  EXPECT_NE(md.find("# Tiny table\n"), std::string::npos) << md;
  EXPECT_NE(md.find("## c_init against eit: change of the median in % (p)"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| f | `fdit` | 1/1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| eit-r | `eit:use_k_nearest=0` | 2/2 |"), std::string::npos) << md;
  // --baseline replaces the campaign's; another campaign file than the runs' is refused.
  const auto own = runCommand(
      fditCommand("bench --from " + runs + " --baseline eit-r --report " + file("c.md")));
  ASSERT_EQ(own.exit_code, 0) << own.output;
  EXPECT_NE(text(file("c.md")).find("## c_init against eit-r"), std::string::npos);
  const std::string other =
      campaign("other", "runs: 1\nproblems: [" + scene("dw-r4") + "]\nplanners: [eit]\n");
  const auto wrong =
      runCommand(fditCommand("bench " + other + " --from " + runs + " --report " + file("d.md")));
  EXPECT_EQ(wrong.exit_code, 2) << wrong.output;
  EXPECT_NE(wrong.output.find("are of campaign report"), std::string::npos) << wrong.output;
  EXPECT_FALSE(fs::exists(file("d.md")));
}

TEST_F(BenchCli, WritesAnOmplLogPerProblemBesideTheRunsThatReadsBackRunByRun) {
  const std::string c = campaign("logs", "runs: 2\nbatches: 2\nproblems: [" + scene("dw-r4") +
                                             ", " + scene("rr-r4") + "]\nplanners: [eit, fdit]\n");
  const std::string runs = file("logs.jsonl");
  const auto r = runCommand(fditCommand("bench " + c + " --out " + runs));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rs = rows(runs);
  for (const std::string problem : {"dw-r4", "rr-r4"}) {
    const std::string path = file("logs." + problem + ".log");
    EXPECT_NE(r.output.find(path), std::string::npos) << r.output;
    const bench::OmplLog log = bench::readOmplLog(path);
    EXPECT_EQ(log.experiment, "logs-" + problem);
    ASSERT_EQ(log.planners.size(), 2u);
    for (const auto& planner : log.planners) {
      const std::string label = planner.name.substr(std::string("geometric_").size());
      auto column = [&](const std::string& name) {
        return static_cast<std::size_t>(
            std::find(planner.properties.begin(), planner.properties.end(), name) -
            planner.properties.begin());
      };
      std::size_t i = 0;
      for (const auto& row : rs) {  // the log lists a planner's runs in the runs file's order
        if (row["problem"] != problem || row["label"] != label) continue;
        ASSERT_LT(i, planner.runs.size());
        const auto& v = planner.runs[i];
        EXPECT_EQ(v[column("seed INTEGER")], std::to_string(row["seed"].get<int>()));
        EXPECT_EQ(v[column("solved BOOLEAN")], row["solved"].get<bool>() ? "1" : "0");
        if (row["solved"].get<bool>()) {
          EXPECT_EQ(std::stod(v[column("best cost REAL")]), row["c_final"].get<double>());
          EXPECT_EQ(std::stod(v[column("first solution cost REAL")]), row["c_init"].get<double>());
        }
        EXPECT_EQ(v[column("batches INTEGER")],
                  std::to_string(row["progress"]["batches"].get<int>()));
        EXPECT_EQ(planner.progress[i].size(), row["cost_over_time"]["costs"].size());
        ++i;
      }
      EXPECT_EQ(i, 2u);
    }
  }
}

// A real row holds everything the issue asks a record to: the spec with its overrides, what
// made the run and where, when, its cost over time at the campaign's rate; numbers as numbers.
TEST_F(BenchCli, ARowRecordsTheSpecTheMakersTheMachineTheDateAndTheCostOverTime) {
  const std::string c = campaign("record",
                                 "runs: 1\nbatches: 2\nprogress_interval: 0.1\n"
                                 "problems: [" +
                                     scene("dw-r4") +
                                     "]\n"
                                     "planners: [\"r=eit:use_k_nearest=0,rewire_factor=1.2\"]\n");
  const std::string runs = file("record.jsonl");
  const auto r = runCommand(fditCommand("bench " + c + " --out " + runs));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rs = rows(runs);
  ASSERT_EQ(rs.size(), 1u);
  const auto& row = rs[0];
  EXPECT_EQ(row["label"], "r");
  EXPECT_EQ(row["planner"], "eit");
  EXPECT_EQ(row["overrides"], nlohmann::json::parse(R"({"use_k_nearest":0,"rewire_factor":1.2})"));
  EXPECT_EQ(row["parameters"]["use_k_nearest"], 0);  // the overrides among every parameter
  EXPECT_EQ(row["parameters"]["rewire_factor"], 1.2);
  EXPECT_EQ(row["parameters"]["samples_per_batch"], 200);
  EXPECT_EQ(row["parameters"]["suboptimality_factor"], "inf");
  EXPECT_EQ(row["fdit_version"], FDIT_VERSION);
  EXPECT_TRUE(row["fdit_commit"].is_string());
  EXPECT_EQ(row["ompl_version"].get<std::string>().substr(0, 2), "1.");
  EXPECT_FALSE(row["host"].get<std::string>().empty());
  EXPECT_FALSE(row["cpu"].get<std::string>().empty());
  const std::string date = row["date"];
  ASSERT_EQ(date.size(), 20u) << date;  // 2026-12-17T07:17:51Z
  EXPECT_EQ(date[4], '-');
  EXPECT_EQ(date[10], 'T');
  EXPECT_EQ(date.back(), 'Z');
  // dw-r4's limit is 0.3 s: the best cost at 0.1, 0.2 and 0.3 s.
  EXPECT_EQ(row["cost_over_time"]["interval"], 0.1);
  ASSERT_EQ(row["cost_over_time"]["costs"].size(), 3u);
  EXPECT_EQ(row["cost_over_time"]["costs"].back(), row["c_final"]);
  for (const char* k : {"index", "run", "seed", "time_limit", "batches", "seconds", "c_final",
                        "wall_time", "states", "state_checks", "motion_checks"}) {
    EXPECT_TRUE(row[k].is_number()) << k << ": " << row[k];
  }
  for (const auto& [name, value] : row["progress"].items()) {
    EXPECT_TRUE(value.is_number()) << name << ": " << value;
  }
}

// Issue 22, findings 5 and 6: a campaign key that decides a run's time or memory is refused
// when the campaign is read, before any run, with the key and the bound. timeout_margin 1e12
// overflowed the hard deadline (every run recorded "timeout", solved ones too), time_scale
// 1e300 passed though the flag stops at 1000, and progress_interval 1e-6 over a limit of 10^6 s
// ran out of memory.
TEST_F(BenchCli, CampaignKeysThatDecideTimeOrMemoryAreRefusedBeforeAnyRun) {
  const std::string problems = "problems: [" + scene("dw-r4") + "]\nplanners: [eit]\n";
  const auto refused = [&](const std::string& name, const std::string& body) {
    const std::string c = campaign(name, body);
    const auto r = runCommand(fditCommand("bench " + c + " --out " + file(name + ".jsonl")));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(file(name + ".jsonl")));
    return r.output;
  };
  EXPECT_EQ(refused("margin", "timeout_margin: 1e12\n" + problems),
            "fdit: error: " + file("margin.yaml") +
                ":2:17: expected a timeout_margin of at most 1e+06 s (a longer one overflows the "
                "run's deadline)\n");
  EXPECT_EQ(refused("scale", "time_scale: 1e300\n" + problems),
            "fdit: error: " + file("scale.yaml") +
                ":2:13: expected a time_scale of at most 1000 (as --time-scale)\n");
  EXPECT_NE(refused("interval", "progress_interval: 0.000001\nproblems:\n  - {scene: " +
                                    scene("dw-r4") + ", time_limit: 1000000}\nplanners: [eit]\n")
                .find(":4:5: problem dw-r4: progress_interval 1e-06 s over its time limit of "
                      "1e+06 s samples a run's cost 1e+12 times, above the limit of 100000 a run; "
                      "raise progress_interval to at least 10 s"),
            std::string::npos);
  // The margin that is allowed still stops a run at its limit plus the margin, and a run that
  // ends in time is recorded as it ended, not as a time-out.
  const std::string c =
      campaign("wide", "runs: 1\nbatches: 1\ntimeout_margin: 1000000\n" + problems);
  const auto r = runCommand(fditCommand("bench " + c + " --out " + file("wide.jsonl")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rs = rows(file("wide.jsonl"));
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0]["status"], "ok") << rs[0].dump();
}

TEST_F(BenchCli, ACampaignFileMistakeIsOneLineWithItsPlace) {
  const std::string c = campaign(
      "bad", "problems: [" + scene("dw-r4") + "]\nplanners:\n  - {planner: eit, parameter: {}}\n");
  const auto r = runCommand(fditCommand("bench " + c));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c + ":4:20: unknown key 'parameter' in a planner"), std::string::npos)
      << r.output;
  const std::string spec =
      campaign("spec", "problems: [" + scene("dw-r4") + "]\nplanners: ['x=fdit:forse=0']\n");
  const auto s = runCommand(fditCommand("bench " + spec + " --out " + file("r.jsonl")));
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_NE(s.output.find("planner spec 'x': unknown parameter 'forse'"), std::string::npos)
      << s.output;
  EXPECT_FALSE(fs::exists(file("r.jsonl")));
}

}  // namespace
}  // namespace fdit
