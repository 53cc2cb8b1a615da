#include "fdit/trace/csv_export.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <type_traits>

#include "fdit/common/number_chars.h"
#include "fdit/common/output_file.h"
#include "fdit/trace/trace_reader.h"

namespace fdit::trace {
namespace {

// One CSV file, written through OutputFile: rows go into a buffer that is handed to the
// stream in large pieces.
class Table {
 public:
  Table(const std::filesystem::path& path, const std::vector<std::string>& columns)
      : file_(path.string()) {
    for (std::size_t i = 0; i < columns.size(); ++i) text(columns[i]);
    end();
  }

  Table& number(double v) {
    separate();
    if (std::isinf(v)) {
      buf_ += v > 0 ? "inf" : "-inf";
    } else if (std::isnan(v)) {
      buf_ += "nan";
    } else {
      char digits[32];
      buf_.append(digits, shortestChars(digits, digits + sizeof digits, v));
    }
    return *this;
  }
  template <class I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
  Table& integer(I v) {
    separate();
    buf_ += std::to_string(v);
    return *this;
  }
  Table& id(SampleId v) {
    separate();
    if (v != kNoSample) buf_ += std::to_string(v);
    return *this;
  }
  Table& boolean(bool v) {
    separate();
    buf_ += v ? "true" : "false";
    return *this;
  }
  Table& empty() {
    separate();
    return *this;
  }
  // Quoted when it holds a comma, a quote or a line break (RFC 4180).
  Table& text(const std::string& s) {
    separate();
    if (s.find_first_of(",\"\n\r") == std::string::npos) {
      buf_ += s;
    } else {
      buf_ += '"';
      for (char c : s) {
        if (c == '"') buf_ += '"';
        buf_ += c;
      }
      buf_ += '"';
    }
    return *this;
  }
  // n numbers, or n empty cells when `v` is shorter (a field the record leaves out).
  Table& numbers(const std::vector<double>& v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) i < v.size() ? number(v[i]) : empty();
    return *this;
  }
  void end() {
    buf_ += '\n';
    ++rows_;
    first_ = true;
    if (buf_.size() > (1u << 20)) flush();
  }

  CsvTable commit() {
    flush();
    file_.commit();
    return {file_.path(), rows_ - 1};  // the header is not a row
  }

 private:
  void separate() {
    if (!first_) buf_ += ',';
    first_ = false;
  }
  void flush() {
    file_.stream().write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

  OutputFile file_;
  std::string buf_;
  bool first_ = true;
  std::uint64_t rows_ = 0;
};

std::vector<std::string> withAxes(std::vector<std::string> columns, const std::string& prefix,
                                  std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) columns.push_back(prefix + std::to_string(i));
  return columns;
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Every sample as added, kept until the end: the batch that prunes it may come much later.
struct SampleRow {
  std::uint32_t batch = 0;
  std::optional<std::uint32_t> pruned;
  Sample sample;
};

}  // namespace

CsvExport exportCsv(const std::string& trace_path, const std::string& dir) {
  TraceReader reader(trace_path);
  const Header& h = reader.header();
  const std::size_t n = h.dimension;
  const std::filesystem::path out(dir);
  auto file = [&out](const char* name) { return out / (std::string(name) + ".csv"); };
  // Before any table is begun: none may replace the trace (d/samples.csv --csv d) or a device.
  std::vector<NamedFile> outputs;
  for (const char* name : {"run", "batches", "samples", "queries", "steps", "charges", "neighbours",
                           "tree", "solutions"}) {
    outputs.push_back({"--csv", file(name).string()});
  }
  refuseOutputsOverInputs(outputs, {{"the input trace", trace_path}});
  createOutputFolder(dir);

  Table batches(file("batches"), {"batch", "iteration", "k", "radius", "informed_measure",
                                  "best_cost", "added", "added_invalid", "pruned", "wall_time"});
  Table queries(file("queries"), withAxes({"query", "batch", "iteration", "vertex", "k",
                                           "elliptical", "steps", "chosen_step", "neighbours"},
                                          "x", n));
  Table steps(file("steps"),
              joined(withAxes(withAxes({"query", "step", "chosen", "negatives", "positives", "phi",
                                        "model", "radius", "along_scale", "across_scale"},
                                       "v", n),
                              "axis", n),
                     withAxes(withAxes({}, "direction", n), "resultant", n)));
  Table charges(
      file("charges"),
      withAxes({"query", "step", "id", "sign", "distance", "metric_distance"}, "force", n));
  Table neighbours(file("neighbours"), {"query", "id"});
  Table tree(file("tree"), {"seq", "iteration", "batch", "kind", "parent", "child", "old_parent",
                            "edge_cost", "cost_to_come"});
  Table solutions(file("solutions"), {"solution", "iteration", "batch", "cost", "first",
                                      "waypoints", "path", "wall_time"});

  std::vector<SampleRow> samples;
  std::map<SampleId, std::size_t> sample_row;
  std::optional<EndEvent> end;
  std::uint64_t solution_count = 0;
  Record record;
  while (reader.next(record)) {
    if (const auto* b = std::get_if<BatchEvent>(&record.event)) {
      std::size_t invalid = 0;
      for (const Sample& s : b->added) {
        invalid += s.valid ? 0 : 1;
        sample_row[s.id] = samples.size();
        samples.push_back({b->batch, std::nullopt, s});
      }
      for (SampleId id : b->pruned) {
        const auto it = sample_row.find(id);
        if (it != sample_row.end()) samples[it->second].pruned = b->batch;
      }
      batches.integer(b->batch).integer(b->iteration).integer(b->k).number(b->radius);
      batches.number(b->informed_measure).number(b->best_cost).integer(b->added.size());
      batches.integer(invalid).integer(b->pruned.size()).number(b->wall_time).end();
    } else if (const auto* q = std::get_if<QueryEvent>(&record.event)) {
      queries.integer(q->query).integer(q->batch).integer(q->iteration).id(q->vertex);
      queries.integer(q->k).boolean(q->elliptical).integer(q->steps.size());
      queries.integer(q->chosen_step).integer(q->neighbours.size()).numbers(q->centre, n).end();
      for (const RefinementStep& s : q->steps) {
        const Ellipsoid& e = s.ellipsoid;
        steps.integer(q->query).integer(s.step).boolean(s.step == q->chosen_step);
        steps.integer(s.negatives).integer(s.positives).number(s.phi).text(e.model);
        steps.number(e.radius).number(e.along_scale).number(e.across_scale);
        steps.numbers(e.v, n).numbers(e.axis_direction, n).numbers(s.direction, n);
        steps.numbers(s.resultant, n).end();
        for (const Charge& c : s.charges) {
          charges.integer(q->query).integer(s.step).id(c.id).integer(static_cast<int>(c.sign));
          charges.number(c.distance).number(c.metric_distance).numbers(c.force, n).end();
        }
      }
      for (SampleId id : q->neighbours) neighbours.integer(q->query).id(id).end();
    } else if (const auto* t = std::get_if<TreeEvent>(&record.event)) {
      tree.integer(record.seq).integer(t->iteration).integer(t->batch).text(kindName(t->kind));
      tree.id(t->parent).id(t->child).id(t->old_parent).number(t->edge_cost);
      tree.number(t->cost_to_come).end();
    } else if (const auto* s = std::get_if<SolutionEvent>(&record.event)) {
      std::string path;
      for (SampleId id : s->path) path += (path.empty() ? "" : " ") + std::to_string(id);
      solutions.integer(++solution_count).integer(s->iteration).integer(s->batch);
      solutions.number(s->cost).boolean(s->first).integer(s->path.size()).text(path);
      solutions.number(s->wall_time).end();
    } else if (const auto* e = std::get_if<EndEvent>(&record.event)) {
      end = *e;
    }
  }

  Table samples_table(file("samples"), withAxes({"id", "batch", "valid", "pruned_batch"}, "x", n));
  for (const SampleRow& r : samples) {
    samples_table.id(r.sample.id).integer(r.batch).boolean(r.sample.valid);
    r.pruned ? samples_table.integer(*r.pruned) : samples_table.empty();
    samples_table.numbers(r.sample.x, n).end();
  }

  Table run(file("run"),
            {"planner",          "seed",         "scene_path",  "scene_instance",  "dimension",
             "detail",           "batch_limit",  "time_limit",  "tool_version",    "git_commit",
             "end_reason",       "end_batch",    "samples",     "invalid_samples", "queries",
             "refinement_steps", "state_checks", "edge_checks", "best_cost",       "truncated",
             "start_time",       "wall_time"});
  run.text(h.planner).integer(h.seed).text(h.scene_path).integer(h.scene_instance);
  run.integer(h.dimension).text(h.detail).integer(h.batch_limit).number(h.time_limit);
  run.text(h.tool_version).text(h.git_commit);
  if (end) {
    run.text(end->reason).integer(end->batch).integer(end->samples);
    run.integer(end->invalid_samples).integer(end->queries).integer(end->refinement_steps);
    run.integer(end->state_checks).integer(end->edge_checks).number(end->best_cost);
  } else {
    for (int i = 0; i < 9; ++i) run.empty();
  }
  run.boolean(reader.truncated()).text(h.start_time);
  end ? run.number(end->wall_time) : run.empty();
  run.end();

  CsvExport result;
  result.truncated = reader.truncated();
  Table* in_order[] = {&run,     &batches,    &samples_table, &queries,  &steps,
                       &charges, &neighbours, &tree,          &solutions};
  for (Table* t : in_order) result.tables.push_back(t->commit());
  return result;
}

}  // namespace fdit::trace
