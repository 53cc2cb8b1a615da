// fdit trace export --csv: every table has one row per thing the trace holds, its columns as
// documented, and its numbers read back to the trace's doubles.

#include <cstdlib>
#include <map>

#include "fdit/trace/csv_export.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

// A CSV file as its header and rows of cells (no quoted commas in what these tests read).
struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  const std::string& at(std::size_t row, const std::string& name) const {
    return rows.at(row).at(column(name));
  }
};

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

Csv readCsv(const std::string& path) {
  std::ifstream in(path);
  Csv csv;
  std::string line;
  if (std::getline(in, line)) csv.columns = cells(line);
  while (std::getline(in, line)) {
    csv.rows.push_back(cells(line));
    EXPECT_EQ(csv.rows.back().size(), csv.columns.size()) << path << ": " << line;
  }
  return csv;
}

class CsvExportTest : public TraceTest {
 protected:
  Csv table(const std::string& name) const { return readCsv(file("csv/" + name + ".csv")); }
};

TEST_F(CsvExportTest, EveryTableHasARowPerRecordPartAndTheDocumentedColumns) {
  const SyntheticRunSpec spec = smallSpec();
  const std::vector<Record> records = writeSynthetic("run.fdtrace", spec);
  const CsvExport e = exportCsv(file("run.fdtrace"), file("csv"));
  EXPECT_FALSE(e.truncated);
  ASSERT_EQ(e.tables.size(), 9u);

  std::size_t samples = 0, queries = 0, steps = 0, charges = 0, neighbours = 0, tree = 0,
              solutions = 0, batches = 0;
  for (const Record& r : records) {
    if (const auto* b = std::get_if<BatchEvent>(&r.event)) {
      ++batches;
      samples += b->added.size();
    } else if (const auto* q = std::get_if<QueryEvent>(&r.event)) {
      ++queries;
      neighbours += q->neighbours.size();
      for (const RefinementStep& s : q->steps) {
        ++steps;
        charges += s.charges.size();
      }
    } else if (std::holds_alternative<TreeEvent>(r.event)) {
      ++tree;
    } else if (std::holds_alternative<SolutionEvent>(r.event)) {
      ++solutions;
    }
  }
  const std::map<std::string, std::size_t> expected = {{"run", 1},
                                                       {"batches", batches},
                                                       {"samples", samples},
                                                       {"queries", queries},
                                                       {"steps", steps},
                                                       {"charges", charges},
                                                       {"neighbours", neighbours},
                                                       {"tree", tree},
                                                       {"solutions", solutions}};
  for (const CsvTable& t : e.tables) {
    const std::string name = std::filesystem::path(t.path).stem().string();
    ASSERT_TRUE(expected.count(name)) << t.path;
    EXPECT_EQ(t.rows, expected.at(name)) << name;
    EXPECT_EQ(table(name).rows.size(), expected.at(name)) << name;
  }
  EXPECT_GT(charges, 0u);

  const Csv s = table("samples");
  EXPECT_EQ(s.columns,
            (std::vector<std::string>{"id", "batch", "valid", "pruned_batch", "x0", "x1", "x2"}));
  const Csv c = table("charges");
  EXPECT_EQ(c.columns.back(), "force2");
  const Csv st = table("steps");
  EXPECT_EQ(st.columns.front(), "query");
  EXPECT_EQ(st.columns.back(), "resultant2");
  const Csv run = table("run");
  EXPECT_EQ(run.at(0, "planner"), syntheticHeader(spec).planner);
  EXPECT_EQ(run.at(0, "dimension"), "3");
}

TEST_F(CsvExportTest, NumbersReadBackExactlyAndPrunedSamplesSayWhen) {
  const std::vector<Record> records = writeSynthetic("run.jsonl", smallSpec());
  exportCsv(file("run.jsonl"), file("csv"));
  std::map<SampleId, Sample> added;
  std::map<SampleId, std::uint32_t> pruned;
  const QueryEvent* first_query = nullptr;
  for (const Record& r : records) {
    if (const auto* b = std::get_if<BatchEvent>(&r.event)) {
      for (const Sample& x : b->added) added[x.id] = x;
      for (SampleId id : b->pruned) pruned[id] = b->batch;
    } else if (const auto* q = std::get_if<QueryEvent>(&r.event)) {
      if (!first_query) first_query = q;
    }
  }
  const Csv s = table("samples");
  ASSERT_EQ(s.rows.size(), added.size());
  for (std::size_t row = 0; row < s.rows.size(); ++row) {
    const SampleId id = static_cast<SampleId>(std::stoul(s.at(row, "id")));
    const Sample& x = added.at(id);
    EXPECT_EQ(s.at(row, "valid"), x.valid ? "true" : "false");
    for (std::size_t a = 0; a < x.x.size(); ++a) {
      EXPECT_EQ(std::strtod(s.at(row, "x" + std::to_string(a)).c_str(), nullptr), x.x[a]);
    }
    EXPECT_EQ(s.at(row, "pruned_batch"),
              pruned.count(id) ? std::to_string(pruned.at(id)) : std::string());
  }
  EXPECT_FALSE(pruned.empty());

  ASSERT_NE(first_query, nullptr);
  const Csv steps = table("steps");
  const RefinementStep& step0 = first_query->steps.at(0);
  EXPECT_EQ(steps.at(0, "query"), std::to_string(first_query->query));
  EXPECT_EQ(steps.at(0, "step"), "0");
  EXPECT_EQ(std::strtod(steps.at(0, "phi").c_str(), nullptr), step0.phi);
  EXPECT_EQ(std::strtod(steps.at(0, "resultant1").c_str(), nullptr), step0.resultant.at(1));
}

TEST_F(CsvExportTest, ASummaryTraceGivesAChargesTableWithItsHeaderOnly) {
  TraceWriterOptions summary;
  summary.detail = TraceDetail::kSummary;
  writeSynthetic("run.fdtrace.zst", smallSpec(), summary);
  const CsvExport e = exportCsv(file("run.fdtrace.zst"), file("csv"));
  const Csv c = table("charges");
  EXPECT_FALSE(c.columns.empty());
  EXPECT_TRUE(c.rows.empty());
  EXPECT_GT(table("steps").rows.size(), 0u);
}

TEST_F(CsvExportTest, ATruncatedTraceExportsItsWholeRecordsAndSaysSo) {
  writeSynthetic("run.jsonl", smallSpec());
  const std::string bytes = slurp(file("run.jsonl"));
  spit(file("cut.jsonl"), bytes.substr(0, bytes.size() * 2 / 3));
  const CsvExport e = exportCsv(file("cut.jsonl"), file("csv"));
  EXPECT_TRUE(e.truncated);
  EXPECT_EQ(table("run").at(0, "truncated"), "true");
  EXPECT_EQ(table("run").at(0, "end_reason"), "");
}

}  // namespace
}  // namespace fdit::trace
