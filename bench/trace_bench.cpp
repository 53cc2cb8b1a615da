// Trace encode/decode throughput and size, on synthetic runs of 1000 elliptical queries
// (8 refinement steps of 20 charges each, 200 samples a batch) in R^2, R^8 and R^16, for each
// encoding and detail level. Every number is measured in this run; each timing is the median
// of --repeats runs. The events are generated once beforehand, so only encoding, I/O and
// decoding are timed.
//
//   fdit_bench_trace [--dims 2,8,16] [--repeats 3] [--zstd-level 1] [--dir /tmp]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "fdit/common/rng.h"
#include "fdit/trace/trace_index.h"
#include "fdit/trace/trace_reader.h"
#include "fdit/trace/trace_writer.h"
#include "support/synthetic_trace.h"

namespace {

using namespace fdit::trace;
using Clock = std::chrono::steady_clock;

class Recorder : public fdit::trace::PlannerObserver {
 public:
  void onBatch(const BatchEvent& e) override { events.emplace_back(e); }
  void onQuery(const QueryEvent& e) override { events.emplace_back(e); }
  void onTree(const TreeEvent& e) override { events.emplace_back(e); }
  void onSolution(const SolutionEvent& e) override { events.emplace_back(e); }
  void onEnd(const EndEvent& e) override { events.emplace_back(e); }
  std::vector<Event> events;
};

template <class F>
double medianSeconds(int repeats, F&& work) {
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    work();
    t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

std::vector<int> parseDims(const char* s) {
  std::vector<int> dims;
  for (const char* p = s; *p;) {
    dims.push_back(std::atoi(p));
    p = std::strchr(p, ',');
    if (!p) break;
    ++p;
  }
  return dims;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> dims = {2, 8, 16};
  int repeats = 3;
  int level = TraceWriterOptions{}.zstd_level;
  std::filesystem::path dir = std::filesystem::temp_directory_path();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--dims") {
      dims = parseDims(argv[i + 1]);
    } else if (a == "--repeats") {
      repeats = std::max(1, std::atoi(argv[i + 1]));
    } else if (a == "--zstd-level") {
      level = std::atoi(argv[i + 1]);
    } else if (a == "--dir") {
      dir = argv[i + 1];
    } else {
      std::fprintf(stderr, "usage: %s [--dims 2,8,16] [--repeats 3] [--zstd-level N] [--dir DIR]\n",
                   argv[0]);
      return 2;
    }
  }
  dir /= "fdit-bench-trace";
  std::filesystem::create_directories(dir);

  std::printf(
      "synthetic runs: 4 batches x 200 samples, 1000 queries x 8 steps x 20 charges; median of "
      "%d, zstd level %d\n",
      repeats, level);
  std::printf("%-4s %-13s %-8s %11s %9s %9s %10s %9s %10s %9s %11s\n", "dim", "format", "detail",
              "KB/1000 q", "write s", "write MB/s", "write ev/s", "read MB/s", "read ev/s",
              "index s", "jump ms/q");
  for (int dim : dims) {
    SyntheticRunSpec spec;
    spec.dimension = static_cast<std::uint32_t>(dim);
    spec.batches = 4;
    spec.samples_per_batch = 200;
    spec.queries_per_batch = 250;
    spec.steps = 8;
    spec.charges = 20;
    Recorder rec;
    emitSyntheticRun(spec, rec);
    const Header header = syntheticHeader(spec);
    const double events = static_cast<double>(rec.events.size());
    double json_full_write = 0;

    for (const char* ext : {".jsonl", ".jsonl.zst", ".fdtrace", ".fdtrace.zst"}) {
      for (TraceDetail detail : {TraceDetail::kFull, TraceDetail::kSummary}) {
        const std::string path = (dir / (std::string("t") + ext)).string();
        TraceWriterOptions options;
        options.detail = detail;
        options.zstd_level = level;
        const double write_s = medianSeconds(repeats, [&] {
          TraceWriter w(path, header, options);
          for (const auto& e : rec.events) w.write(e);
          w.close();
        });
        const double bytes = static_cast<double>(std::filesystem::file_size(path));
        std::uint64_t decoded = 0;
        const double read_s = medianSeconds(repeats, [&] {
          TraceReader r(path);
          Record record;
          std::uint64_t n = 0;
          while (r.next(record)) ++n;
          decoded = r.truncatedAt();
          if (n != rec.events.size()) std::abort();
        });
        const double index_s = medianSeconds(repeats, [&] { IndexedTrace t(path); });
        IndexedTrace trace(path);
        fdit::StableRng rng(7);
        const int jumps = 200;
        const double jump_s = medianSeconds(repeats, [&] {
          for (int j = 0; j < jumps; ++j) trace.readQuery(rng.next() % 1000);
        });
        if (detail == TraceDetail::kFull && std::string(ext) == ".jsonl") json_full_write = write_s;
        // MB/s counts the decoded stream (what the encoder produces), so compressed and plain
        // files of one encoding compare on the same work.
        const double mb = static_cast<double>(decoded) / 1e6;
        std::printf("%-4d %-13s %-8s %11.1f %9.3f %9.1f %10.0f %9.1f %10.0f %9.3f %11.3f\n", dim,
                    ext, detailName(detail), bytes / 1024.0, write_s, mb / write_s,
                    events / write_s, mb / read_s, events / read_s, index_s,
                    1000.0 * jump_s / jumps);
      }
    }
    std::printf("     (R^%d full JSON: %.1f us of writing per query)\n", dim,
                1e6 * json_full_write / 1000.0);
  }
  std::printf(
      "KB/1000 q: file size of the whole trace; MB/s: decoded (uncompressed) bytes per second;\n"
      "index s: IndexedTrace's scan; jump ms/q: readQuery of a random query through the index\n");
  std::filesystem::remove_all(dir);
  return 0;
}
