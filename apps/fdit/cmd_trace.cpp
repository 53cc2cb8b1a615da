#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "fdit/cli/number_checks.h"
#include "fdit/common/input_error.h"
#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"
#include "fdit/trace/csv_export.h"
#include "fdit/trace/json_codec.h"
#include "fdit/trace/replay.h"
#include "fdit/trace/trace_diff.h"
#include "fdit/trace/trace_index.h"
#include "fdit/trace/trace_reader.h"
#include "fdit/trace/trace_verdict.h"
#include "fdit/trace/trace_writer.h"
#include "programs.h"

namespace fdit::cli {
namespace {

using namespace fdit::trace;

std::string formatName(const TraceReader& r) {
  return std::string(r.encoding() == Encoding::kJsonLines ? "JSON Lines" : "fdit binary") +
         (r.compressed() ? ", zstd" : "");
}

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

// What `trace info` reports, gathered in one pass that decodes and checks every record as
// `trace validate` does (so info does not call a damaged trace fine).
struct TraceSummary {
  std::uint64_t counts[kEventTypeCount] = {};
  std::uint64_t records = 0;
  bool have_query = false;
  std::uint64_t first_query = 0, last_query = 0;
  std::uint32_t last_batch = 0;
  bool have_time = false;
  double first_time = 0, last_time = 0;
  std::vector<SolutionEvent> solutions;
  std::optional<EndEvent> end;
  bool truncated = false;
  std::uint64_t truncated_at = 0;
};

TraceSummary summarize(TraceReader& reader) {
  TraceSummary s;
  RecordKey key;
  Record r;
  ReplayState state;
  auto noteTime = [&](double t) {
    if (!s.have_time) s.first_time = t;
    s.have_time = true;
    s.last_time = t;
  };
  while (reader.advance(key)) {
    ++s.counts[static_cast<int>(key.type)];
    ++s.records;
    s.last_batch = key.batch;
    if (key.type == EventType::kQuery) {
      if (!s.have_query) s.first_query = key.query;
      s.have_query = true;
      s.last_query = key.query;
    }
    decodeChecked(reader, state, r);
    if (key.type == EventType::kBatch || key.type == EventType::kSolution ||
        key.type == EventType::kEnd) {
      std::visit(
          [&](const auto& e) {
            using E = std::decay_t<decltype(e)>;
            if constexpr (std::is_same_v<E, BatchEvent> || std::is_same_v<E, SolutionEvent> ||
                          std::is_same_v<E, EndEvent>) {
              noteTime(e.wall_time);
            }
            if constexpr (std::is_same_v<E, SolutionEvent>) s.solutions.push_back(e);
            if constexpr (std::is_same_v<E, EndEvent>) s.end = e;
          },
          r.event);
    }
  }
  s.truncated = reader.truncated();
  s.truncated_at = reader.truncatedAt();
  return s;
}

nlohmann::ordered_json infoJson(const TraceReader& reader, const TraceSummary& s) {
  const Header& h = reader.header();
  nlohmann::ordered_json j;
  j["file"] = reader.path();
  j["encoding"] = reader.encoding() == Encoding::kJsonLines ? "jsonl" : "binary";
  j["compressed"] = reader.compressed();
  j["size"] = reader.fileSize();
  j["schema"] = h.schema;
  j["tool_version"] = h.tool_version;
  j["git_commit"] = h.git_commit;
  j["planner"] = h.planner;
  j["seed"] = h.seed;
  j["detail"] = h.detail;
  j["dimension"] = h.dimension;
  j["scene_path"] = h.scene_path;
  j["scene_hash"] = h.scene_hash;
  j["records"] = s.records;
  nlohmann::ordered_json counts;
  for (int t = 1; t < kEventTypeCount; ++t) {
    counts[typeName(static_cast<EventType>(t))] = s.counts[t];
  }
  j["counts"] = counts;
  j["first_time"] = s.have_time ? nlohmann::json(s.first_time) : nlohmann::json(nullptr);
  j["last_time"] = s.have_time ? nlohmann::json(s.last_time) : nlohmann::json(nullptr);
  nlohmann::json sols = nlohmann::json::array();
  for (const auto& sol : s.solutions) {
    sols.push_back({{"wall_time", sol.wall_time},
                    {"cost", sol.cost},
                    {"batch", sol.batch},
                    {"first", sol.first}});
  }
  j["solutions"] = sols;
  j["end_reason"] = s.end ? nlohmann::json(s.end->reason) : nlohmann::json(nullptr);
  j["truncated"] = s.truncated;
  j["truncated_at"] = s.truncated ? nlohmann::json(s.truncated_at) : nlohmann::json(nullptr);
  return j;
}

void printInfo(const TraceReader& reader, const TraceSummary& s) {
  const Header& h = reader.header();
  std::cout << "file            " << reader.path() << " (" << formatName(reader) << ", "
            << reader.fileSize() << " bytes)\n"
            << "schema          " << h.schema << "   tool " << h.tool_version << "   commit "
            << (h.git_commit.empty() ? "unknown" : h.git_commit) << "\n"
            << "planner         " << h.planner << "   seed " << h.seed << "   detail " << h.detail
            << "\n"
            << "scene           " << (h.scene_path.empty() ? "(none)" : h.scene_path) << "   hash "
            << (h.scene_hash.empty() ? "-" : h.scene_hash) << "   " << h.dimension << "-D\n"
            << "limits          time " << number(h.time_limit) << " s, batches "
            << (h.batch_limit ? std::to_string(h.batch_limit) : std::string("none")) << "\n";
  if (!h.start_time.empty()) std::cout << "started         " << h.start_time << "\n";
  std::cout << "records         " << s.records;
  const char* sep = ": ";
  for (int t = 1; t < kEventTypeCount; ++t) {
    std::cout << sep << typeName(static_cast<EventType>(t)) << " " << s.counts[t];
    sep = ", ";
  }
  std::cout << "\n";
  if (s.have_query) {
    std::cout << "queries         " << s.first_query << " .. " << s.last_query << "\n";
  }
  if (s.have_time) {
    std::cout << "time span       " << number(s.first_time) << " .. " << number(s.last_time)
              << " s (wall_time of batch, solution and end records)\n";
  }
  std::cout << "solutions       " << s.solutions.size();
  if (!s.solutions.empty()) {
    const auto& first = s.solutions.front();
    const auto& last = s.solutions.back();
    std::cout << ": first cost " << number(first.cost) << " at " << number(first.wall_time)
              << " s (batch " << first.batch << "), last cost " << number(last.cost) << " at "
              << number(last.wall_time) << " s";
  }
  std::cout << "\n";
  if (s.end) {
    std::cout << "end             " << s.end->reason << " after " << number(s.end->wall_time)
              << " s, batch " << s.end->batch << "\n";
  }
  std::cout << "truncated       ";
  if (s.truncated) {
    std::cout << "yes, after byte " << s.truncated_at
              << (reader.compressed() ? " of the decompressed data" : "") << " ("
              << (s.end ? "the end record is there but the file is cut"
                        : "no end record: the run did not finish writing")
              << ")\n";
  } else {
    std::cout << "no\n";
  }
}

struct InfoOptions {
  std::string file;
  bool json = false;
};

void runInfo(const InfoOptions& o) {
  TraceReader reader(o.file);
  const TraceSummary s = summarize(reader);
  if (o.json) {
    std::cout << infoJson(reader, s).dump() << "\n";
  } else {
    printInfo(reader, s);
  }
}

// Exit codes: 0 valid, 1 truncated (valid up to the cut), 2 damaged or inconsistent.
void runValidate(const std::string& file) {
  TraceReader reader(file);
  // Decodes and replays every record; the replay log only a drawing needs is not kept.
  const TraceIndex index = TraceIndex::build(reader, /*keep_log=*/false);
  std::cout << traceVerdict(file, reader, index) << "\n";
  if (index.truncated()) throw CLI::RuntimeError(1);
}

struct ConvertOptions {
  std::string in, out, detail;
};

void runConvert(const ConvertOptions& o) {
  traceFormatForPath(o.out);  // a bad extension is a usage error before anything is written
  refuseOutputsOverInputs({{"the output", o.out}}, {{"the input trace", o.in}});
  TraceReader reader(o.in);
  TraceWriterOptions options;
  options.detail = parseDetail(o.detail.empty() ? reader.header().detail : o.detail);
  if (reader.header().detail == "summary" && options.detail == TraceDetail::kFull) {
    throw UsageError(o.in + " is a summary trace; it has no charges to write at detail full");
  }
  Record r;
  std::uint64_t n = 0;
  TraceWriter writer(o.out, reader.header(), options);
  try {
    while (reader.next(r)) {
      writer.write(r.event);
      ++n;
    }
  } catch (...) {
    writer.discard();  // a damaged input leaves no half-converted output, and OUT as it was
    throw;
  }
  writer.close();
  std::cout << "wrote " << o.out << ": " << n << " records";
  if (reader.truncated()) {
    std::cout << " (the input is truncated after byte " << reader.truncatedAt()
              << "; its whole records were converted)";
  }
  std::cout << "\n";
}

struct DiffOptions {
  std::string a, b;
  bool exact = false;
  bool decisions_only = false;
};

// Like diff(1): exit 0 when the runs are the same — their set-up (planner, scene, seed,
// parameters, ...) and every decision — and 1 when they differ anywhere; with
// --decisions-only, the set-up may differ (eit against fdit on one seed).
void runDiff(const DiffOptions& o) {
  const trace::TraceDiff d = trace::diffTraces(o.a, o.b, trace::DiffOptions{o.exact});
  std::cout << trace::describeDiff(d);
  if (d.first || (!o.decisions_only && !d.header.empty())) throw CLI::RuntimeError(1);
}

struct QueryOptions {
  std::string file;
  std::uint64_t query = 0;
  int step = -1;
};

void runQuery(const QueryOptions& o) {
  IndexedTrace trace(o.file);
  const auto at = trace.index().query(o.query);
  if (!at) {
    throw UsageError(o.file + " has no query " + std::to_string(o.query) + " (it has " +
                     std::to_string(trace.index().queries()) + " queries)");
  }
  const QueryEvent q = trace.readQuery(o.query);
  if (o.step < 0) {
    std::string line;
    appendJson(line, at->seq, q, {});
    std::cout << line;
    return;
  }
  if (static_cast<std::size_t>(o.step) >= q.steps.size()) {
    throw UsageError("query " + std::to_string(o.query) + " has " + std::to_string(q.steps.size()) +
                     " steps (0.." + std::to_string(static_cast<long>(q.steps.size()) - 1) +
                     "), so no step " + std::to_string(o.step));
  }
  std::cout << stepJson(q, at->seq, static_cast<std::size_t>(o.step)) << "\n";
}

struct ExportOptions {
  std::string file, csv;
};

void runExport(const ExportOptions& o) {
  const CsvExport e = exportCsv(o.file, o.csv);
  for (const CsvTable& t : e.tables) std::cout << t.path << "  " << t.rows << " rows\n";
  if (e.truncated) {
    std::cerr << "fdit: warning: " << o.file
              << " is truncated; the tables hold its records up to the cut\n";
  }
}

}  // namespace

void addTraceCommand(CLI::App& app) {
  CLI::App* trace = addCommand(app, "trace");
  trace->require_subcommand(1);

  auto info = std::make_shared<InfoOptions>();
  CLI::App* i = trace->add_subcommand("info", "Header, record counts, time span, solutions, size");
  i->add_option("file", info->file, "Trace file (.jsonl, .jsonl.zst, .fdtrace, .fdtrace.zst)")
      ->required();
  i->add_flag("--json", info->json, "Print one JSON object instead of the table");
  i->callback([info] { runInfo(*info); });

  auto file = std::make_shared<std::string>();
  CLI::App* v = trace->add_subcommand(
      "validate", "Decode every record and replay it; exit 0 valid, 1 truncated, 2 damaged");
  v->add_option("file", *file, "Trace file")->required();
  v->callback([file] { runValidate(*file); });

  auto conv = std::make_shared<ConvertOptions>();
  CLI::App* c = trace->add_subcommand(
      "convert",
      "Rewrite a trace in the encoding OUT's extension names (and/or at summary detail)");
  c->add_option("in", conv->in, "Trace to read")->required();
  c->add_option("out", conv->out, "Trace to write: .jsonl, .jsonl.zst, .fdtrace or .fdtrace.zst")
      ->required();
  c->add_option("--detail", conv->detail, "full or summary (default: the input's)")
      ->check(CLI::IsMember({"full", "summary"}));
  c->callback([conv] { runConvert(*conv); });

  auto diff = std::make_shared<DiffOptions>();
  CLI::App* d = trace->add_subcommand(
      "diff",
      "Where two runs part: header differences, the first record whose decisions differ "
      "(wall-clock fields aside), neighbour sets of matching queries; exit 0 when the headers "
      "and every decision are the same, 1 when either differs");
  d->add_option("a", diff->a, "First trace")->required();
  d->add_option("b", diff->b, "Second trace")->required();
  d->add_flag("--exact", diff->exact,
              "Also every other field of every record (steps, charges, counters), wall-clock "
              "fields aside: for a change meant to leave the run as it was");
  d->add_flag("--decisions-only", diff->decisions_only,
              "Exit 0 when every decision is the same even if the headers differ (planner, "
              "seed, parameters: e.g. eit against fdit)");
  d->callback([diff] { runDiff(*diff); });

  auto query = std::make_shared<QueryOptions>();
  CLI::App* q =
      trace->add_subcommand("query", "Print one neighbour query (or one of its steps) as JSON");
  q->add_option("file", query->file, "Trace file")->required();
  q->add_option("--query", query->query, "Query number (as in the query field)")
      ->check(wholeNumber(0))
      ->required();
  q->add_option("--step", query->step, "Only this refinement step, 0-based")
      ->check(wholeNumber(0, std::numeric_limits<int>::max()));
  q->callback([query] { runQuery(*query); });

  auto exp = std::make_shared<ExportOptions>();
  CLI::App* x = trace->add_subcommand(
      "export",
      "Write the trace as tidy CSV tables (run, batches, samples, queries, steps, charges, "
      "neighbours, tree, solutions), one row per thing, for pandas, R or a spreadsheet");
  x->add_option("file", exp->file, "Trace file")->required();
  x->add_option("--csv", exp->csv, "Folder to write the .csv files into (created if missing)")
      ->required();
  x->callback([exp] { runExport(*exp); });
}

}  // namespace fdit::cli
