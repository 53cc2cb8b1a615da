#pragma once

// A benchmark campaign: problems × planner specs × runs at a time scale, and the list of runs it
// stands for. Written as a YAML file (`fdit bench CAMPAIGN.yaml`, format: bench/README.md) or
// built from `fdit bench`'s flags. Its id is a hash of everything that decides what the runs
// are, so a runs file, a shard or a resumed campaign can be told apart from another campaign's.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "fdit/bench/benchmark.h"

namespace fdit::bench {

struct Problem {
  std::string name;        // the table's problem: the scene's name unless the campaign renames it
  std::string scene_file;  // as the runs name it: relative to the working directory when below it
  std::string scene_hash;  // content hash of the scene file
  double time_limit = 0;   // seconds, after the time scale
  int instance_count = 0;  // generator instances the scene offers; runs cycle through them
  int runs = 0;            // > 0: runs of every planner on this problem, whatever the planner says
  std::vector<std::string> files;  // what loading the scene read: its file, then any URDF
};

struct PlannerEntry {
  PlannerSpec spec;
  int runs = 0;  // > 0: this planner's runs per problem
};

// Which rows the report compares with which (`report:` in a campaign file).
struct AnchorSet {
  std::string file;                                           // a run CSV of bench/anchors
  std::vector<std::pair<std::string, std::string>> planners;  // our label -> its planner column
};
struct ReportSettings {
  std::string title;
  std::vector<std::string> baselines;  // labels every row's c_init is compared with
  std::vector<AnchorSet> anchors;
};

struct Campaign {
  std::string name;
  std::string source;  // the campaign file, or "the command line"
  std::vector<Problem> problems;
  std::vector<PlannerEntry> planners;
  int runs = 20;                    // default runs per problem and planner
  double time_scale = 1;            // already applied to the problems' time limits
  unsigned batches = 0;             // > 0: every run stops after this many batches (repeatable)
  double progress_interval = 0.05;  // seconds between the samples of a run's cost over time
  double timeout_margin = 10;       // seconds past a run's time limit before it is killed
  ReportSettings report;

  // Runs of `planner` on `problem`.
  int runsOf(std::size_t problem, std::size_t planner) const;
  // 16 hex digits over the name, the problems (scene content, time limits), the planner specs,
  // the run counts, the batch limit and the sampling interval.
  std::string id() const;
};

// What `fdit bench` may change in a campaign file from the command line (0: keep the file's).
struct CampaignOverrides {
  int runs = 0;
  double time_scale = 0;
  unsigned batches = 0;
};

// Reads a campaign file. Scene paths are relative to the campaign file; each scene is loaded
// (its own mistakes at its own lines). Any mistake throws InputError with file, line and column.
Campaign loadCampaignFile(const std::string& path, const CampaignOverrides& overrides = {});

// The campaign `fdit bench --scene F… --planner SPEC… --runs N` stands for, named "bench"
// (scene paths as given). UsageError for two planners with one label or two scenes of one name.
Campaign campaignOf(const std::vector<std::string>& scene_files,
                    const std::vector<PlannerSpec>& planners, int runs, double time_scale,
                    unsigned batches);

// The runs of every problem and planner when they are all the same, else 0.
int uniformRuns(const Campaign& campaign);
// The campaign with `runs` runs of every problem and planner (as `--runs` makes it).
Campaign withRuns(Campaign campaign, int runs);

// One run of the campaign.
struct PlannedRun {
  std::size_t index = 0;  // position in the campaign's run list
  std::size_t of = 0;     // the list's length
  std::size_t problem = 0, planner = 0;
  int run = 1;  // 1-based; its seed is the run number
  unsigned seed = 1;
  int instance = 0;  // 0: the scene has none
};

// Every run, run-major: run 1 of every problem and planner, then run 2, … — so a campaign cut
// short holds a few runs of every cell rather than all of some and none of others.
std::vector<PlannedRun> runList(const Campaign& campaign);

// `--shard i/N`: the runs whose index is i − 1 modulo N, i in 1..N.
struct Shard {
  std::size_t index = 1, count = 1;
  bool contains(std::size_t run_index) const { return run_index % count == index - 1; }
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};
// Throws UsageError unless `text` is "i/N" with 1 <= i <= N.
Shard parseShard(const std::string& text);

}  // namespace fdit::bench
