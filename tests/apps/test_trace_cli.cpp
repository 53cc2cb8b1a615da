// `fdit trace ...` and `fdit plan --trace`, driven the way a user drives them.

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "fdit/scene/scene_file.h"
#include "fdit/trace/replay.h"
#include "fdit/trace/trace_index.h"
#include "support/run_command.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

CommandResult fdit(const std::string& args) {
  return runCommand(fditCommand(args));
}
std::string scene(const std::string& name) {
  return std::string(FDIT_SOURCE_DIR) + "/scenes/" + name;
}

// Every line of a JSON Lines trace with the wall-clock fields (names containing "time") removed.
std::vector<nlohmann::json> withoutClocks(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line);
    for (auto it = j.begin(); it != j.end();) {
      it = it.key().find("time") != std::string::npos ? j.erase(it) : std::next(it);
    }
    out.push_back(std::move(j));
  }
  return out;
}

TEST_F(TraceTest, InfoReportsCountsSolutionsAndTruncation) {
  writeSynthetic("t.fdtrace.zst", smallSpec());
  auto r = fdit("trace info --json " + file("t.fdtrace.zst"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["encoding"], "binary");
  EXPECT_TRUE(j["compressed"].get<bool>());
  EXPECT_EQ(j["counts"]["query"], 9);
  EXPECT_EQ(j["counts"]["batch"], 3);
  EXPECT_EQ(j["counts"]["end"], 1);
  EXPECT_EQ(j["solutions"].size(), 2u);
  EXPECT_FALSE(j["truncated"].get<bool>());

  const std::string bytes = slurp(file("t.fdtrace.zst"));
  spit(file("cut.fdtrace.zst"), bytes.substr(0, bytes.size() / 2));
  r = fdit("trace info " + file("cut.fdtrace.zst"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("truncated       yes, after byte"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fdit binary, zstd"), std::string::npos) << r.output;
}

TEST_F(TraceTest, ValidateSaysValidTruncatedOrDamaged) {
  writeSynthetic("t.jsonl", smallSpec());
  auto r = fdit("trace validate " + file("t.jsonl"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("valid fdit-trace/1"), std::string::npos) << r.output;

  std::string bytes = slurp(file("t.jsonl"));
  spit(file("cut.jsonl"), bytes.substr(0, bytes.size() - 30));
  r = fdit("trace validate " + file("cut.jsonl"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("truncated after byte"), std::string::npos) << r.output;

  // A tree edge to a sample no batch added: decodes, but does not replay.
  bytes.replace(bytes.find("\"child\":", bytes.find("\"type\":\"tree\"")) + 8, 1, "9999");
  spit(file("bad.jsonl"), bytes);
  r = fdit("trace validate " + file("bad.jsonl"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is a sample no batch added"), std::string::npos) << r.output;
}

TEST_F(TraceTest, ConvertRoundTripsAndSummarizes) {
  writeSynthetic("t.jsonl", smallSpec());
  auto r = fdit("trace convert " + file("t.jsonl") + " " + file("t.fdtrace"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = fdit("trace convert " + file("t.fdtrace") + " " + file("back.jsonl"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(file("t.jsonl")), slurp(file("back.jsonl")));
  EXPECT_LT(slurp(file("t.fdtrace")).size(), slurp(file("t.jsonl")).size() / 2);

  r = fdit("trace convert --detail summary " + file("t.jsonl") + " " + file("s.jsonl.zst"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const auto& rec : readAll(file("s.jsonl.zst"))) {
    if (const auto* q = std::get_if<QueryEvent>(&rec.event)) {
      for (const auto& s : q->steps) EXPECT_TRUE(s.charges.empty());
    }
  }
  r = fdit("trace convert --detail full " + file("s.jsonl.zst") + " " + file("f.jsonl"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = fdit("trace convert " + file("t.jsonl") + " " + file("t.txt"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown extension"), std::string::npos) << r.output;
}

TEST_F(TraceTest, QueryPrintsOneQueryOrOneStep) {
  const auto reported = writeSynthetic("t.fdtrace", smallSpec());
  const QueryEvent* want = nullptr;
  for (const auto& rec : reported) {
    if (const auto* q = std::get_if<QueryEvent>(&rec.event); q && q->query == 4) want = q;
  }
  ASSERT_NE(want, nullptr);
  auto r = fdit("trace query " + file("t.fdtrace") + " --query 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["type"], "query");
  EXPECT_EQ(j["query"], 4);
  EXPECT_EQ(j["vertex"], want->vertex);
  ASSERT_EQ(j["steps"].size(), want->steps.size());
  EXPECT_EQ(j["steps"][1]["charges"].size(), want->steps[1].charges.size());

  r = fdit("trace query " + file("t.fdtrace") + " --query 4 --step 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["type"], "step");
  EXPECT_EQ(j["step"], 1);
  EXPECT_EQ(j["query"], 4);
  EXPECT_EQ(j["phi"].get<double>(), want->steps[1].phi);
  EXPECT_EQ(j["charges"][0]["id"], want->steps[1].charges[0].id);

  r = fdit("trace query " + file("t.fdtrace") + " --query 99");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("has no query 99 (it has 9 queries)"), std::string::npos) << r.output;
  r = fdit("trace query " + file("t.fdtrace") + " --query 4 --step 5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("has 2 steps"), std::string::npos) << r.output;
}

TEST_F(TraceTest, PlanTraceRefusesUntracedPlannersAndLeavesNoFile) {
  auto r = fdit("plan --scene " + scene("corridor-2d.yaml") + " --planner rrtconnect --trace " +
                file("x.jsonl"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("planner rrtconnect does not record traces; use eit or fdit"),
            std::string::npos)
      << r.output;
  r = fdit("plan --scene " + scene("corridor-2d.yaml") + " --planner fdit --trace " +
           file("x.txt"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown extension"), std::string::npos) << r.output;
  r = fdit("plan --scene " + scene("no-such-scene.yaml") + " --planner fdit --trace " +
           file("x.jsonl"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(std::filesystem::is_empty(dir_)) << "a failed plan left a file behind";
}

// What the planner reported and what the trace holds agree: final cost, query count.
TEST_F(TraceTest, APlannerRunsTraceHoldsWhatThePlannerReported) {
  for (const std::string planner : {"fdit", "eit"}) {
    const std::string path = file(planner + ".fdtrace.zst");
    auto r = fdit("plan --scene " + scene("corridor-2d.yaml") + " --planner " + planner +
                  " --seed 4 --batches 3 --json --trace " + path);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto plan = nlohmann::json::parse(r.output);
    IndexedTrace trace(path);
    EXPECT_EQ(trace.header().planner, planner);
    EXPECT_EQ(trace.header().seed, 4u);
    EXPECT_EQ(trace.header().batch_limit, 3u);
    // The embedded scene stands in for the file: it loads and is the same problem.
    const scene::Scene embedded = scene::loadSceneText(trace.header().scene_yaml, "embedded scene");
    const scene::Scene original = scene::loadSceneFile(scene("corridor-2d.yaml"));
    EXPECT_EQ(embedded.dimension, trace.header().dimension);
    EXPECT_EQ(embedded.obstacles.size(), original.obstacles.size());
    EXPECT_EQ(embedded.start, original.start);
    EXPECT_EQ(trace.header().scene_hash, original.source_hash);
    ReplayState state;
    trace.seekSeq(0);
    replayUntil(trace.reader(), state, [](const RecordKey&) { return false; });
    ASSERT_TRUE(state.end());
    EXPECT_EQ(state.end()->reason, "batch limit");
    EXPECT_EQ(state.queries(), plan["progress"]["nearest neighbour calls"].get<std::uint64_t>());
    EXPECT_EQ(state.queries(), state.end()->queries);
    if (plan["solved"].get<bool>()) {
      ASSERT_TRUE(state.best()) << planner;
      EXPECT_DOUBLE_EQ(state.best()->cost, plan["c_final"].get<double>()) << planner;
      EXPECT_DOUBLE_EQ(state.solutions().front().cost, plan["c_init"].get<double>()) << planner;
    }
  }
}

TEST_F(TraceTest, SameSeedAndBatchesGiveTheSameTraceButForClocks) {
  for (const std::string planner : {"fdit", "eit", "fdit --set variant=reference"}) {
    for (const char* name : {"a.jsonl", "b.jsonl"}) {
      auto r = fdit("plan --scene " + scene("rr-r4.yaml") + " --planner " + planner +
                    " --seed 7 --batches 2 --time 30 --trace " + file(name));
      ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const auto a = withoutClocks(file("a.jsonl"));
    const auto b = withoutClocks(file("b.jsonl"));
    ASSERT_EQ(a.size(), b.size()) << planner;
    EXPECT_GT(a.size(), 100u) << planner;
    for (std::size_t i = 0; i < a.size(); ++i)
      ASSERT_EQ(a[i], b[i]) << planner << " line " << i + 1;
  }
}

// A Python that has pandas, or "" (Debian's python3-pandas serves /usr/bin/python3, which
// need not be the first python3 on PATH).
std::string pythonWithPandas() {
  for (const std::string python : {"python3", "/usr/bin/python3"}) {
    if (runCommand(python + " -c 'import pandas'").exit_code == 0) return python;
  }
  return "";
}

TEST_F(TraceTest, ExportWritesTidyTablesThatTheReadmesPandasExampleReads) {
  ASSERT_EQ(fdit("plan --scene " + scene("corridor-2d.yaml") +
                 " --planner fdit --seed 2 --batches 2 --time 60 --trace " + file("c.fdtrace"))
                .exit_code,
            0);
  auto r = fdit("trace export " + file("c.fdtrace") + " --csv " + file("tables"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* table : {"run", "batches", "samples", "queries", "steps", "charges",
                            "neighbours", "tree", "solutions"}) {
    const std::string path = file("tables") + "/" + table + ".csv";
    EXPECT_NE(r.output.find(path + "  "), std::string::npos) << table << "\n" << r.output;
    EXPECT_TRUE(std::filesystem::is_regular_file(path)) << path;
  }
  r = fdit("trace export " + file("c.fdtrace"));
  EXPECT_EQ(r.exit_code, 2) << r.output;  // --csv is required

  // The README shows examples/python/trace_tables.py as it is, and it runs on these tables.
  const std::string example =
      slurp(std::string(FDIT_SOURCE_DIR) + "/examples/python/trace_tables.py");
  ASSERT_FALSE(example.empty());
  EXPECT_NE(slurp(std::string(FDIT_SOURCE_DIR) + "/README.md").find(example), std::string::npos)
      << "README.md's Python example differs from examples/python/trace_tables.py";
  const std::string python = pythonWithPandas();
  if (python.empty()) {
    if (std::getenv("CI")) FAIL() << "CI must have pandas (scripts/deps.sh --tests)";
    GTEST_SKIP() << "no python3 with pandas here (Debian: python3-pandas); the example was not run";
  }
  r = runCommand(python + " " + FDIT_SOURCE_DIR + "/examples/python/trace_tables.py " +
                 file("tables"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fdit seed 2 "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Name: phi"), std::string::npos) << r.output;
}

TEST_F(TraceTest, DiffFindsWhereTwoRunsPartAndNothingInTheSameRun) {
  auto plan = [&](const std::string& planner, const std::string& name) {
    const auto r = fdit("plan --scene " + scene("dw-r4.yaml") + " --planner " + planner +
                        " --seed 3 --batches 3 --time 30 --trace " + file(name));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  };
  plan("fdit", "fdit.fdtrace");
  plan("fdit", "fdit-again.jsonl.zst");  // the same run in the other encoding
  plan("eit", "eit.fdtrace");
  plan("fdit --set variant=reference", "reference.fdtrace");
  plan("eit --set variant=reference", "eit-reference.fdtrace");

  const auto same = fdit("trace diff " + file("fdit.fdtrace") + " " + file("fdit-again.jsonl.zst"));
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("first       none"), std::string::npos) << same.output;
  EXPECT_NE(same.output.find("headers     the same run set-up"), std::string::npos);

  // FDIT* bends the neighbour search, so the runs part at a query's neighbours; the trace
  // numbers samples differently (it keeps invalid ones) and the comparison is not fooled.
  const auto parted = fdit("trace diff " + file("eit.fdtrace") + " " + file("fdit.fdtrace"));
  EXPECT_EQ(parted.exit_code, 1) << parted.output;
  EXPECT_NE(parted.output.find("header      planner: eit -> fdit"), std::string::npos);
  EXPECT_NE(parted.output.find(": neighbours only in A:"), std::string::npos) << parted.output;

  // The authors' code is their EIT* with r-disc neighbours (eit with variant=reference) except
  // where the force code runs: the forward expansion of a vertex whose list is stale, first of
  // all the start's in batch 0, where the charge pool is still empty. That is where the two
  // runs part.
  const auto reference =
      fdit("trace diff " + file("eit-reference.fdtrace") + " " + file("reference.fdtrace"));
  EXPECT_EQ(reference.exit_code, 1) << reference.output;
  EXPECT_NE(reference.output.find("header      planner: eit -> fdit"), std::string::npos);
  EXPECT_EQ(reference.output.find("parameter variant"), std::string::npos) << reference.output;
  EXPECT_NE(reference.output.find("first       seq 2 (batch 0): query 1 at vertex 0"),
            std::string::npos)
      << reference.output;

  // A run cut short is compared as far as it goes.
  std::filesystem::copy_file(file("fdit.fdtrace"), file("cut.fdtrace"));
  std::filesystem::resize_file(file("cut.fdtrace"),
                               std::filesystem::file_size(file("cut.fdtrace")) / 2);
  const auto cut = fdit("trace diff " + file("fdit.fdtrace") + " " + file("cut.fdtrace"));
  EXPECT_EQ(cut.exit_code, 1) << cut.output;
  EXPECT_NE(cut.output.find("B ends here; A goes on"), std::string::npos) << cut.output;
  EXPECT_NE(cut.output.find("(truncated)"), std::string::npos) << cut.output;

  // Runs whose set-up differs are not the same run even where every decision agrees: the same
  // run at summary detail differs in its header alone. --decisions-only asks about the
  // decisions alone (the old behaviour, for eit against fdit on one seed).
  const auto summary = fdit("plan --scene " + scene("dw-r4.yaml") +
                            " --planner fdit --seed 3 --batches 3 --time 30 --trace-detail "
                            "summary --trace " +
                            file("summary.fdtrace"));
  ASSERT_EQ(summary.exit_code, 0) << summary.output;
  const auto detail = fdit("trace diff " + file("fdit.fdtrace") + " " + file("summary.fdtrace"));
  EXPECT_EQ(detail.exit_code, 1) << detail.output;
  EXPECT_NE(detail.output.find("header      detail: full -> summary"), std::string::npos)
      << detail.output;
  EXPECT_NE(detail.output.find("first       none"), std::string::npos) << detail.output;
  const auto decisions =
      fdit("trace diff --decisions-only " + file("fdit.fdtrace") + " " + file("summary.fdtrace"));
  EXPECT_EQ(decisions.exit_code, 0) << decisions.output;
  const auto help = fdit("trace diff --help");
  EXPECT_NE(help.output.find("1 when either differs"), std::string::npos) << help.output;

  const auto bad = fdit("trace diff " + file("fdit.fdtrace") + " " + file("none.fdtrace"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("none.fdtrace"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace fdit::trace
