// What opening a trace at a moment costs, as a user meets it: whole `fdit` processes timed
// from spawn to exit (wall clock, and CPU from wait4), each cell run once per round in a
// rotating order so that load drifts hit every cell alike. Cells: `fdit render --query N` and
// `fdit inspect --query N --screenshot` at an early and the last query, each cold (no
// TRACE.fdidx: the process scans the trace and writes the index) and warm (the index is there);
// and `fdit trace validate`; each for this build and, with --before, an older one (A/B, the
// pairs interleaved, with the after/before ratio of their medians).
//
//   fdit_bench_trace_open --trace T [--fdit build/fdit] [--before OLD/fdit] [--rounds 9]
//                         [--early 10] [--no-inspect] [--out DIR]
//
// Prints, per cell, the median wall time [q1-q3] (min-max) and the median CPU. The trace must
// have settled (2 s unmodified) for its index to be written; the program waits if it has not.

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "fdit/trace/index_file.h"
#include "fdit/trace/trace_index.h"
#include "median_range.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Run {
  double wall = 0, cpu = 0;
  double first_frame_ms = -1;  // inspect: what it reports for its first frame (the jump)
};

// Runs argv to completion with stdout to `out` and stderr to /dev/null; exits the bench if it
// fails (except for validate's exit 1, a truncated trace).
Run spawn(const std::vector<std::string>& argv, bool allow_exit1,
          const std::string& out = "/dev/null") {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto t0 = Clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) {
    std::fprintf(stderr, "cannot run %s\n", args[0]);
    std::exit(2);
  }
  int status = 0;
  rusage use{};
  wait4(pid, &status, 0, &use);
  Run r;
  r.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  r.cpu = static_cast<double>(use.ru_utime.tv_sec + use.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(use.ru_utime.tv_usec + use.ru_stime.tv_usec);
  posix_spawn_file_actions_destroy(&actions);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  if (code != 0 && !(allow_exit1 && code == 1)) {
    std::string line;
    for (const auto& a : argv) line += a + " ";
    std::fprintf(stderr, "failed (exit %d): %s\n", code, line.c_str());
    std::exit(2);
  }
  return r;
}

// "wrote X.png (WxH): set-up N ms, first frame N ms, then X ms a frame" (fdit inspect).
double firstFrameMs(const std::string& stdout_file) {
  std::FILE* f = std::fopen(stdout_file.c_str(), "r");
  if (!f) return -1;
  char line[4096];
  double ms = -1;
  while (std::fgets(line, sizeof line, f)) {
    if (const char* at = std::strstr(line, "first frame ")) ms = std::atof(at + 12);
  }
  std::fclose(f);
  return ms;
}

struct Cell {
  std::string name;
  std::vector<std::string> argv;
  bool cold = false;  // remove the index file before each run
  bool validate = false;
  std::vector<Run> runs;
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(at);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

}  // namespace

int main(int argc, char** argv) {
  std::string trace, fdit = "build/fdit", before, out = fs::temp_directory_path().string();
  int rounds = 9;
  std::uint64_t early = 10;
  bool inspect = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--trace") {
      trace = value();
    } else if (a == "--fdit") {
      fdit = value();
    } else if (a == "--before") {
      before = value();
    } else if (a == "--rounds") {
      rounds = std::max(1, std::atoi(value().c_str()));
    } else if (a == "--early") {
      early = std::strtoull(value().c_str(), nullptr, 10);
    } else if (a == "--no-inspect") {
      inspect = false;
    } else if (a == "--out") {
      out = value();
    } else {
      std::fprintf(stderr,
                   "usage: %s --trace T [--fdit build/fdit] [--before OLD/fdit] [--rounds 9] "
                   "[--early 10] [--no-inspect] [--out DIR]\n",
                   argv[0]);
      return a == "--help" ? 0 : 2;
    }
  }
  if (trace.empty()) {
    std::fprintf(stderr, "--trace is required (--help)\n");
    return 2;
  }
  // The last query, from an index built in memory (no file written by this look).
  const fdit::trace::IndexedTrace look(trace, fdit::trace::IndexCache::kMemory);
  const auto numbers = look.index().queryNumbers();
  if (numbers.empty()) {
    std::fprintf(stderr, "%s has no queries\n", trace.c_str());
    return 2;
  }
  const std::uint64_t last = numbers.back();
  const std::string index_file = fdit::trace::indexPathFor(trace);
  // Wait until the trace has settled, so that its index file is written.
  const auto settled = fs::last_write_time(trace) + std::chrono::seconds(3);
  while (fs::file_time_type::clock::now() < settled) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }

  const std::string png = (fs::path(out) / "fdit-bench-open.png").string();
  const std::string said = (fs::path(out) / "fdit-bench-open.txt").string();
  std::vector<Cell> cells;
  // Each cell for this build and, given --before, for the older one: the pair runs in the same
  // rotating order, so a before/after ratio is of runs under the same load.
  std::vector<std::pair<std::string, std::string>> programs{{fdit, ""}};
  if (!before.empty()) programs.push_back({before, " (before)"});
  for (const std::uint64_t q : {early, last}) {
    for (const bool cold : {true, false}) {
      const std::string when = std::string(cold ? "cold" : "warm");
      for (const auto& [program, tag] : programs) {
        cells.push_back({"render --query " + std::to_string(q) + " " + when + tag,
                         {program, "render", trace, "--query", std::to_string(q), "--out", png},
                         cold,
                         false,
                         {}});
        if (inspect) {
          cells.push_back(
              {"inspect --query " + std::to_string(q) + " --screenshot " + when + tag,
               {program, "inspect", trace, "--query", std::to_string(q), "--screenshot", png},
               cold,
               false,
               {}});
        }
      }
    }
  }
  for (const auto& [program, tag] : programs) {
    cells.push_back(
        {"trace validate" + tag, {program, "trace", "validate", trace}, false, true, {}});
  }

  for (int r = 0; r < rounds; ++r) {
    for (std::size_t k = 0; k < cells.size(); ++k) {
      Cell& c = cells[(k + static_cast<std::size_t>(r)) % cells.size()];
      if (c.cold) {
        fs::remove(index_file);
      } else if (!c.validate && !fs::exists(index_file)) {
        spawn(c.argv, false);  // writes the index: the warm run finds it
      }
      c.runs.push_back(spawn(c.argv, c.validate, said));
      c.runs.back().first_frame_ms = firstFrameMs(said);
    }
  }
  fs::remove(png);
  fs::remove(said);

  std::printf("%s: %zu queries (last %llu); %d rounds, cells in rotating order\n", trace.c_str(),
              numbers.size(), static_cast<unsigned long long>(last), rounds);
  std::printf("%-44s %9s %19s %19s %8s %s\n", "cell", "wall s", "[q1-q3]", "(min-max)", "CPU s",
              "first frame ms [q1-q3]");
  for (const Cell& c : cells) {
    std::vector<double> wall, cpu, first;
    for (const Run& r : c.runs) {
      wall.push_back(r.wall), cpu.push_back(r.cpu);
      if (r.first_frame_ms >= 0) first.push_back(r.first_frame_ms);
    }
    std::printf("%-44s %9.3f     [%.3f-%.3f]     (%.3f-%.3f) %8.3f", c.name.c_str(),
                quantile(wall, 0.5), quantile(wall, 0.25), quantile(wall, 0.75), quantile(wall, 0),
                quantile(wall, 1), quantile(cpu, 0.5));
    if (!first.empty()) {
      std::printf(" %.0f [%.0f-%.0f]", quantile(first, 0.5), quantile(first, 0.25),
                  quantile(first, 0.75));
    }
    std::printf("\n");
  }
  // Ratios of runs of the same round (one run each a round), median (min..max).
  const auto ratio = [&](const std::string& a, const std::string& b, const char* what) {
    const Cell *x = nullptr, *y = nullptr;
    for (const Cell& c : cells) {
      if (c.name == a) x = &c;
      if (c.name == b) y = &c;
    }
    if (!x || !y || x->runs.size() != y->runs.size() || x->runs.empty()) return;
    std::vector<double> r;
    for (std::size_t i = 0; i < x->runs.size(); ++i) r.push_back(x->runs[i].wall / y->runs[i].wall);
    std::printf("%-64s %.3f (%.3f..%.3f)\n", what, quantile(r, 0.5), quantile(r, 0),
                quantile(r, 1));
  };
  std::printf("wall-time ratios of the same round, median (min..max):\n");
  const std::string q_early = std::to_string(early), q_last = std::to_string(last);
  for (const std::string& tag : {std::string(""), std::string(" (before)")}) {
    if (!inspect || (!tag.empty() && before.empty())) continue;
    ratio("inspect --query " + q_last + " --screenshot warm" + tag,
          "inspect --query " + q_early + " --screenshot warm" + tag,
          ("inspect warm, query " + q_last + " / query " + q_early + tag).c_str());
  }
  if (!before.empty()) {
    for (const Cell& c : cells) {
      const std::string tag = " (before)";
      if (c.name.size() < tag.size() ||
          c.name.compare(c.name.size() - tag.size(), tag.size(), tag) != 0) {
        continue;
      }
      const std::string after = c.name.substr(0, c.name.size() - tag.size());
      ratio(after, c.name, (after + ": after / before").c_str());
    }
  }
  std::printf("load (1-minute average) at the end: %.2f\n", fdit::bench_programs::loadAverage());
  return 0;
}
