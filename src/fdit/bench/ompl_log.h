#pragma once

// OMPL's benchmark log format: the text ompl::tools::Benchmark::saveResultsToFile writes (OMPL
// 1.5.2, src/ompl/tools/benchmark/src/Benchmark.cpp), one experiment a file, which OMPL's
// scripts/ompl_benchmark_statistics.py loads into the SQLite database Planner Arena reads.
// Written from a campaign's runs, one file per problem; read back by this project's own reader,
// which checks the structure that script relies on.
//
// What a log holds for our runs: the experiment (campaign and problem, host, start date, the
// CPU, the time limit, fdit's version and commit and OMPL's as experiment properties); per
// planner label a planner "geometric_LABEL" whose common properties are every parameter's
// value; per run the run properties below; and per run its best cost over time at the
// campaign's sampling interval as the progress properties "best cost REAL" and "time REAL".
//
//   best cost REAL                   c_final (empty when unsolved)
//   first solution cost REAL         c_init
//   first solution time REAL         t_init, seconds
//   graph states INTEGER             vertices at the end
//   instance INTEGER, run INTEGER, seed INTEGER
//   motion collision checks INTEGER, state collision checks INTEGER
//   solved BOOLEAN                   an exact solution
//   status ENUM                      6 Exact solution, 4 Timeout (unsolved), 7 Crash (the
//                                    process crashed, was killed, timed out or failed)
//   time REAL                        the solve call's seconds (the process's when it failed)
//   NAME INTEGER|REAL                each of the planner's own counters at the end (batches, …)

#include <string>
#include <utility>
#include <vector>

#include "fdit/bench/benchmark.h"

namespace fdit::bench {

// The log of `problem`'s runs (in the order given, grouped by label in first-seen order).
// std::invalid_argument when there are none.
std::string omplBenchmarkLog(const std::vector<BenchRun>& runs, const std::string& problem);

// One log per problem, `prefix` + problem + ".log"; returns the paths written (each whole or
// not at all).
std::vector<std::string> writeOmplLogs(const std::vector<BenchRun>& runs,
                                       const std::string& prefix);

// A log read back, every value as the text it was written as ("" where a run has none).
struct OmplLog {
  std::string library, version;  // the first line: "<library> version <version>"
  std::string experiment;
  std::vector<std::pair<std::string, std::string>> experiment_properties;  // "name TYPE", value
  std::string host, date, setup, cpu;
  std::string seed;
  double time_limit = 0, memory_limit = 0, total_time = 0;
  int run_count = -1;
  std::vector<std::vector<std::string>> enums;  // name, then each value's description
  struct Planner {
    std::string name;
    std::vector<std::pair<std::string, std::string>> common;      // name, value
    std::vector<std::string> properties;                          // "time REAL", …
    std::vector<std::vector<std::string>> runs;                   // one value per property
    std::vector<std::string> progress_properties;                 // "best cost REAL", "time REAL"
    std::vector<std::vector<std::vector<std::string>>> progress;  // run, time point, value
  };
  std::vector<Planner> planners;
};

// Reads a log as ompl_benchmark_statistics.py does, but strictly: every count must match what
// follows and every line must be where the format puts it. InputError with file and line.
OmplLog readOmplLog(const std::string& path);
OmplLog parseOmplLog(const std::string& text, const std::string& file_label);

}  // namespace fdit::bench
