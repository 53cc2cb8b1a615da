// A trace's sidecar index, TRACE.fdidx (index_file.h), as IndexedTrace opens it: every input is
// the index file of one of three small real traces (fuzz/index-traces/, one an encoding), the
// one whose fingerprint the input names (the plain binary trace when it names none). Each
// input is tried twice:
//
// - as it is: the checks at the front (magic, format, fingerprint, length, CRC) turn away
//   almost every mutation, and then the contract is the cache's: the index is rebuilt and
//   rewritten, and every answer (queries, records, batch starts, the state replayed from the
//   index at several records, the moments found by wall time) equals a fresh scan's;
// - forged: the input's body behind the trace's own fingerprint and a right CRC, so the
//   mutations reach the tables and the replay log. A forged index may be accepted (a CRC is
//   not a signature), and what the tables say without a record to check it against (which
//   record a batch starts at, wall times, the replay log) is then trusted; but every answer a
//   read returns must still be the trace's own (the query numbered q, the record numbered s,
//   a record of batch b) or be refused as a user's error, never a crash, leak or UB.
//
// The trace copies get a fixed modification time, so a committed index of one of them (the
// seeds: scripts/fuzz.sh) fits it in every run.

#include <fcntl.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fdit/trace/binary_codec.h"
#include "fdit/trace/index_file.h"
#include "fdit/trace/json_codec.h"
#include "fdit/trace/replay.h"
#include "fdit/trace/replay_checkpoints.h"
#include "fdit/trace/trace_index.h"
#include "fuzz_support.h"

namespace {

namespace fs = std::filesystem;
using namespace fdit::trace;

// 2020-01-01T00:00:00Z: old enough for an index to be written (kSettleSeconds), and the same
// in every run, so the fingerprints in the committed corpus stay right.
constexpr std::int64_t kFixedMtime = 1577836800;
constexpr std::size_t kPreamble = 48;  // magic, format, fingerprint, body length, body CRC
constexpr std::size_t kFingerprintAt = 12;
constexpr std::size_t kFingerprintSize = 24;

[[noreturn]] void wrong(const std::string& what) {
  std::fprintf(stderr, "fuzz_index: %s\n", what.c_str());
  std::abort();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

void writeFile(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) fdit::fuzz::reportEscaped(("cannot write " + path).c_str());
}

std::string canonical(const Record& r) {
  std::string s;
  appendJson(s, r, {});
  return s;
}

// Everything a replayed state holds, as text.
std::string stateText(const ReplayState& s) {
  std::ostringstream o;
  o.precision(17);
  o << s.batch() << " " << s.iteration() << " " << s.records() << " " << s.queries() << " "
    << (s.lastQuery() ? *s.lastQuery() + 1 : 0) << " " << s.wallTime() << " " << s.aliveCount()
    << " " << s.treeSize() << " " << s.solutions().size() << " " << (s.best() ? s.best()->cost : -1)
    << " " << s.end().has_value() << "\n";
  for (const SampleState& x : s.samples()) {
    o << x.id << " " << x.valid << x.alive << x.in_tree << " " << x.batch_added << " "
      << x.batch_pruned << " " << x.parent << " " << x.edge_cost << " " << x.cost_to_come;
    for (double v : s.point(x)) o << " " << v;
    o << "\n";
  }
  for (const auto& [a, b] : s.invalidEdges()) o << "invalid " << a << " " << b << "\n";
  return o.str();
}

// The records readSeq is asked for: the first and the last each checkpoint leads to (every
// record would cost a stride's decoding each, and tell no more about the index).
std::vector<std::uint64_t> probedSeqs(const TraceIndex& ix) {
  std::vector<std::uint64_t> seqs;
  for (std::uint64_t c = 0; c < ix.records(); c += TraceIndex::kStride) {
    seqs.push_back(c);
    seqs.push_back(std::min(c + TraceIndex::kStride, ix.records()) - 1);
  }
  return seqs;
}

// Every answer an open gives, through its index, as text: equal text, equal answers.
std::string answers(IndexedTrace& t) {
  std::ostringstream o;
  const TraceIndex& ix = t.index();
  const std::uint64_t n = ix.records();
  o << n << " " << ix.queries() << " " << ix.batches() << " " << ix.truncated() << " "
    << ix.truncatedAt() << " " << ix.solutionSeqs().size() << "\n";
  for (std::uint64_t q : ix.queryNumbers()) {
    o << canonical(Record{ix.query(q)->seq, t.readQuery(q)});
  }
  for (std::uint64_t s : probedSeqs(ix)) o << canonical(t.readSeq(s));
  Record r;
  for (std::uint32_t b : ix.batchNumbers()) {
    t.seekBatch(b);
    if (!t.reader().next(r)) wrong("no record at a batch start");
    o << "batch " << b << " " << canonical(r);
  }
  ReplayCheckpoints checkpoints(ix, t.reader().path());
  for (std::uint64_t s : {n, n / 2, std::uint64_t{0}, n - n / 3}) {
    o << "before " << s << " " << stateText(checkpoints.before(s));
  }
  for (const auto& e : ix.timedEntries()) {
    o << "after " << e.wall_time << " " << checkpoints.firstTimedAfter(e.wall_time) << "\n";
  }
  return o.str();
}

struct Trace {
  std::string path;
  TraceFingerprint fingerprint;
  std::string good;                              // its index file as a fresh scan writes it
  std::string fresh;                             // answers() through that index
  std::vector<std::string> records;              // canonical, by seq
  std::map<std::uint64_t, std::string> queries;  // canonical, by query number
};

const std::array<Trace, 3>& traces() {
  static const std::array<Trace, 3> all = [] {
    std::array<Trace, 3> ts;
    const char* names[] = {"corridor.fdtrace", "corridor.fdtrace.zst", "corridor.jsonl"};
    const fs::path dir = fs::path(fdit::fuzz::scratchFolder()) / "index";
    fs::create_directories(dir);
    for (std::size_t i = 0; i < ts.size(); ++i) {
      Trace& t = ts[i];
      t.path = (dir / names[i]).string();
      writeFile(t.path, readFile(std::string(FDIT_SOURCE_DIR) + "/fuzz/index-traces/" + names[i]));
      const timespec times[2] = {{kFixedMtime, 0}, {kFixedMtime, 0}};
      if (::utimensat(AT_FDCWD, t.path.c_str(), times, 0) != 0) wrong("cannot date " + t.path);
      const auto fp = fingerprintOf(t.path);
      if (!fp) wrong("cannot read " + t.path);
      t.fingerprint = *fp;
      IndexedTrace fresh(t.path, IndexCache::kMemory);
      t.good = encodeIndex(fresh.index(), t.fingerprint);
      t.fresh = answers(fresh);
      TraceReader reader(t.path);
      Record r;
      while (reader.next(r)) {
        t.records.push_back(canonical(r));
        if (const auto* q = std::get_if<QueryEvent>(&r.event)) t.queries[q->query] = canonical(r);
      }
    }
    return ts;
  }();
  return all;
}

const Trace& traceNamedBy(std::string_view input) {
  const auto& ts = traces();
  for (const Trace& t : ts) {
    if (input.size() >= kPreamble &&
        input.substr(kFingerprintAt, kFingerprintSize) ==
            std::string_view(t.good).substr(kFingerprintAt, kFingerprintSize)) {
      return t;
    }
  }
  return ts[0];
}

template <class F>
void cleanly(F body) {
  try {
    body();
  } catch (const fdit::InputError&) {   // "the file changed after it was indexed", a bad record
  } catch (const std::out_of_range&) {  // IndexedTrace's "no such record"
  }
}

// An index accepted from a file that is not the good one (a right CRC over wrong tables: the
// forged half, or a mutation as it is whose CRC the fuzzer matched from its comparisons): each
// answer read through it is the trace's own, or refused as a user's error.
void checkForged(const Trace& t, IndexedTrace& opened) {
  const TraceIndex& ix = opened.index();
  for (std::uint64_t q : ix.queryNumbers()) {
    cleanly([&] {
      const QueryEvent e = opened.readQuery(q);
      const auto it = t.queries.find(q);
      if (it == t.queries.end() || canonical(Record{ix.query(q)->seq, e}) != it->second) {
        wrong("query " + std::to_string(q) + " read through a forged index is not the trace's");
      }
    });
  }
  for (std::uint64_t s : probedSeqs(ix)) {
    cleanly([&] {
      const std::string r = canonical(opened.readSeq(s));
      if (s >= t.records.size() || r != t.records[s]) {
        wrong("record " + std::to_string(s) + " read through a forged index is not the trace's");
      }
    });
  }
  for (std::uint32_t b : ix.batchNumbers()) {
    cleanly([&] {
      opened.seekBatch(b);
      RecordKey key;
      if (opened.reader().advance(key) && key.batch != b) {
        wrong("batch " + std::to_string(b) + " sought through a forged index starts elsewhere");
      }
    });
  }
  cleanly([&] {
    ReplayCheckpoints checkpoints(ix, t.path);
    for (std::uint64_t s : {ix.records(), ix.records() / 2}) checkpoints.before(s);
    for (const auto& e : ix.timedEntries()) checkpoints.firstTimedAfter(e.wall_time);
  });
}

// As it is: a cache's contract.
void asItIs(const Trace& t, std::string_view input) {
  const std::string index_path = indexPathFor(t.path);
  writeFile(index_path, input);
  IndexedTrace opened(t.path);
  if (opened.indexFromFile()) {
    if (input != t.good) {
      checkForged(t, opened);
    } else if (answers(opened) != t.fresh) {
      wrong("the good index read from its file gave other answers than a scan");
    }
    return;
  }
  // Refused and rebuilt: the scan's tables are the fresh ones (so are all answers from them),
  // and they replaced the file.
  if (encodeIndex(opened.index(), t.fingerprint) != t.good) wrong("a rebuilt index differs");
  if (readFile(index_path) != t.good) wrong("a refused index was not rewritten with the scan's");
}

// Forged: its body behind a right preamble.
void forged(const Trace& t, std::string_view input) {
  const std::string_view body = input.size() >= kPreamble ? input.substr(kPreamble) : input;
  std::string file = t.good.substr(0, kPreamble - 12);
  for (int b = 0; b < 8; ++b)
    file.push_back(static_cast<char>(std::uint64_t{body.size()} >> (8 * b)));
  const std::uint32_t crc = frameChecksum(body);
  for (int b = 0; b < 4; ++b) file.push_back(static_cast<char>(crc >> (8 * b)));
  file += body;
  writeFile(indexPathFor(t.path), file);
  // Most forged tables fail their checks; the rebuild that follows a refusal is the one the
  // input as it is went through (and costs a scan), so it is not repeated here.
  if (!loadIndexFile(t.path)) return;
  IndexedTrace opened(t.path);
  if (!opened.indexFromFile()) wrong("an index loadIndexFile accepted was not used");
  if (file == t.good) {
    if (answers(opened) != t.fresh) wrong("the good index gave other answers than a scan");
  } else {
    checkForged(t, opened);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const Trace& t = traceNamedBy(input);
  try {  // a cache refuses quietly: nothing escapes an open with the index as it is
    asItIs(t, input);
  } catch (const std::exception& e) {
    wrong(std::string("an index read as it is threw: ") + e.what());
  }
  forged(t, input);
  return 0;
}
