#pragma once

// Shared by the trace suites: a scratch folder per test (scratch_folder.h), an observer that
// keeps what it is given, and synthetic traces written in each of the four formats.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fdit/trace/json_codec.h"
#include "fdit/trace/trace_reader.h"
#include "fdit/trace/trace_writer.h"
#include "support/read_file.h"
#include "support/scratch_folder.h"
#include "support/synthetic_trace.h"

namespace fdit::trace {

inline const std::vector<std::string>& allExtensions() {
  static const std::vector<std::string> e = {".jsonl", ".jsonl.zst", ".fdtrace", ".fdtrace.zst"};
  return e;
}

// "jsonl_zst" for ".jsonl.zst": test names for suites run once per format.
inline std::string extensionName(const ::testing::TestParamInfo<std::string>& p) {
  std::string n = p.param.substr(1);
  for (char& c : n) c = c == '.' ? '_' : c;
  return n;
}

// Keeps every event, numbered as the writer numbers them.
class Recorder : public PlannerObserver {
 public:
  explicit Recorder(bool charges = true) : charges_(charges) {}
  bool wantsCharges() const override { return charges_; }
  void onBatch(const BatchEvent& e) override { keep(e); }
  void onQuery(const QueryEvent& e) override { keep(e); }
  void onTree(const TreeEvent& e) override { keep(e); }
  void onSolution(const SolutionEvent& e) override { keep(e); }
  void onEnd(const EndEvent& e) override { keep(e); }
  std::vector<Record> records;

 private:
  template <class E>
  void keep(const E& e) {
    records.emplace_back();
    records.back().seq = records.size() - 1;
    records.back().event.template emplace<E>(e);
  }
  bool charges_;
};

// Forwards to several observers (a writer and a recorder side by side).
class Tee : public PlannerObserver {
 public:
  Tee(PlannerObserver& a, PlannerObserver& b) : a_(a), b_(b) {}
  bool wantsCharges() const override { return a_.wantsCharges() && b_.wantsCharges(); }
  void onBatch(const BatchEvent& e) override { a_.onBatch(e), b_.onBatch(e); }
  void onQuery(const QueryEvent& e) override { a_.onQuery(e), b_.onQuery(e); }
  void onTree(const TreeEvent& e) override { a_.onTree(e), b_.onTree(e); }
  void onSolution(const SolutionEvent& e) override { a_.onSolution(e), b_.onSolution(e); }
  void onEnd(const EndEvent& e) override { a_.onEnd(e), b_.onEnd(e); }

 private:
  PlannerObserver& a_;
  PlannerObserver& b_;
};

inline SyntheticRunSpec smallSpec() {
  SyntheticRunSpec s;
  s.dimension = 3;
  s.batches = 3;
  s.samples_per_batch = 6;
  s.queries_per_batch = 3;
  s.steps = 2;
  s.charges = 3;
  return s;
}

// A record as canonical JSON: equal strings mean equal records (the round-trip suite checks
// that the encoding carries every field).
inline std::string canonical(const Record& r) {
  std::string s;
  appendJson(s, r, {});
  return s;
}

inline std::vector<Record> readAll(const std::string& path, bool* truncated = nullptr) {
  TraceReader reader(path);
  std::vector<Record> out;
  Record r;
  while (reader.next(r)) out.push_back(r);
  if (truncated) *truncated = reader.truncated();
  return out;
}

inline void spit(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

class TraceTest : public test::ScratchFolder {
 protected:
  // Writes the spec's run to `name`; returns what the planner side reported.
  std::vector<Record> writeSynthetic(const std::string& name, const SyntheticRunSpec& spec,
                                     TraceWriterOptions options = {}) {
    TraceWriter writer(file(name), syntheticHeader(spec), options);
    Recorder rec(options.detail == TraceDetail::kFull);
    Tee tee(writer, rec);
    emitSyntheticRun(spec, tee);
    writer.close();
    return rec.records;
  }
};

}  // namespace fdit::trace
