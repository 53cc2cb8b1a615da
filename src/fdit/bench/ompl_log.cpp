#include "fdit/bench/ompl_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "fdit/bench/bench_record.h"
#include "fdit/common/input_error.h"
#include "fdit/common/limits.h"
#include "fdit/common/output_file.h"

namespace fdit::bench {
namespace {

// OMPL 1.5.2's PlannerStatus values in order, as its log lists them (ABORT has no text of its
// own there).
const char* const kStatusNames[] = {
    "Unknown status",       "Invalid start",  "Invalid goal", "Unrecognized goal type", "Timeout",
    "Approximate solution", "Exact solution", "Crash",        "Unknown status"};
constexpr int kTimeout = 4, kExactSolution = 6, kCrash = 7;

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  // The shortest of %.15g, %.16g and %.17g that reads back as the same double.
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}
std::string optional(const std::optional<double>& v) {
  return v ? num(*v) : "";
}
bool whole(double v) {
  return std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9e15;
}

// "2024-05-01T12:34:56Z" as "2024-05-01 12:34:56", the form SQLite reads as a DATETIME.
std::string logDate(const std::string& iso) {
  std::string d = iso;
  std::replace(d.begin(), d.end(), 'T', ' ');
  if (!d.empty() && d.back() == 'Z') d.pop_back();
  return d.empty() ? "unknown" : d;
}

std::string distinct(const std::vector<BenchRun>& runs, std::string Provenance::*field,
                     const char* separator) {
  std::vector<std::string> seen;
  for (const BenchRun& r : runs) {
    const std::string& v = r.provenance.*field;
    if (!v.empty() && std::find(seen.begin(), seen.end(), v) == seen.end()) seen.push_back(v);
  }
  std::string out;
  for (const std::string& v : seen) out += (out.empty() ? "" : separator) + v;
  return out;
}

// The run properties of every base kind, sorted as OMPL writes them.
const std::vector<std::string>& baseProperties() {
  static const std::vector<std::string> names = {"best cost REAL",
                                                 "first solution cost REAL",
                                                 "first solution time REAL",
                                                 "graph states INTEGER",
                                                 "instance INTEGER",
                                                 "motion collision checks INTEGER",
                                                 "run INTEGER",
                                                 "seed INTEGER",
                                                 "solved BOOLEAN",
                                                 "state collision checks INTEGER",
                                                 "status ENUM",
                                                 "time REAL"};
  return names;
}

std::string baseValue(const BenchRun& r, const std::string& property) {
  const bool ok = r.status == run_status::kOk;
  if (property == "best cost REAL") return r.solved ? optional(r.c_final) : "";
  if (property == "first solution cost REAL") return r.solved ? optional(r.c_init) : "";
  if (property == "first solution time REAL") return r.solved ? optional(r.t_init) : "";
  if (property == "graph states INTEGER") return ok ? std::to_string(r.states) : "";
  if (property == "instance INTEGER") return std::to_string(r.instance);
  if (property == "motion collision checks INTEGER")
    return ok ? std::to_string(r.motion_checks) : "";
  if (property == "run INTEGER") return std::to_string(r.run);
  if (property == "seed INTEGER") return std::to_string(r.seed);
  if (property == "solved BOOLEAN") return r.solved ? "1" : "0";
  if (property == "state collision checks INTEGER") return ok ? std::to_string(r.state_checks) : "";
  if (property == "status ENUM") {
    return std::to_string(!ok ? kCrash : r.solved ? kExactSolution : kTimeout);
  }
  if (property == "time REAL") return num(ok && r.wall_time > 0 ? r.wall_time : r.seconds);
  return "";
}

void plannerBlock(std::ostream& out, const std::string& label,
                  const std::vector<const BenchRun*>& runs) {
  out << "geometric_" << label << "\n";
  // Common properties: every parameter's value (the first run that lists them), the planner
  // and the spec's overrides.
  std::map<std::string, std::string> common;
  for (const BenchRun* r : runs) {
    if (r->parameters.empty()) continue;
    for (const auto& [k, v] : r->parameters) common[k] = v;
    break;
  }
  const BenchRun& first = *runs.front();
  common["fdit planner"] = first.planner_name.empty() ? label : first.planner_name;
  std::string overrides;
  for (const auto& [k, v] : first.overrides)
    overrides += (overrides.empty() ? "" : ",") + k + "=" + v;
  common["fdit overrides"] = overrides.empty() ? "none" : overrides;
  out << common.size() << " common properties\n";
  for (const auto& [k, v] : common) out << k << " = " << v << "\n";

  // Run properties: the base ones and each counter the planner reported, INTEGER when every
  // value is whole.
  std::map<std::string, bool> counters;  // name -> all whole
  std::set<std::string> base;
  for (const std::string& p : baseProperties()) base.insert(p.substr(0, p.rfind(' ')));
  for (const BenchRun* r : runs) {
    for (const auto& [k, v] : r->progress) {
      if (base.count(k) || k == "best cost") continue;
      auto [it, fresh] = counters.emplace(k, true);
      it->second = it->second && whole(v);
      (void)fresh;
    }
  }
  std::vector<std::string> properties = baseProperties();
  for (const auto& [k, all_whole] : counters)
    properties.push_back(k + (all_whole ? " INTEGER" : " REAL"));
  std::sort(properties.begin(), properties.end());
  out << properties.size() << " properties for each run\n";
  for (const std::string& p : properties) out << p << "\n";
  out << runs.size() << " runs\n";
  for (const BenchRun* r : runs) {
    for (const std::string& p : properties) {
      std::string value = baseValue(*r, p);
      const std::string name = p.substr(0, p.rfind(' '));
      if (counters.count(name)) {
        for (const auto& [k, v] : r->progress) {
          if (k == name) value = whole(v) ? std::to_string(static_cast<long long>(v)) : num(v);
        }
      }
      out << value << "; ";
    }
    out << "\n";
  }
  // Progress: the best cost at each sampling time ("best cost REAL" sorts before "time REAL").
  out << "2 progress properties for each run\nbest cost REAL\ntime REAL\n";
  out << runs.size() << " runs\n";
  for (const BenchRun* r : runs) {
    double interval = r->cost_interval;
    std::vector<double> costs = r->costs;
    if (costs.empty() && r->time_limit > 0) {  // a row written before costs were sampled
      interval = 0.05;
      costs = sampleCosts(r->solutions, interval, r->time_limit);
    }
    for (std::size_t k = 0; k < costs.size(); ++k) {
      // k interval to the nanosecond, so 3 × 0.05 reads 0.15.
      const double t = std::round(static_cast<double>(k + 1) * interval * 1e9) / 1e9;
      out << num(costs[k]) << "," << num(t) << ",;";
    }
    out << "\n";
  }
  out << ".\n";
}

// Reads a log line by line, every mistake an InputError at its line.
class LogReader {
 public:
  LogReader(const std::string& text, std::string file) : file_(std::move(file)) {
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      if (end == std::string::npos) {
        lines_.push_back(text.substr(start));
        break;
      }
      lines_.push_back(text.substr(start, end - start));
      start = end + 1;
    }
  }

  OmplLog read() {
    OmplLog log;
    const auto first = tokens(peek());
    if (first.size() >= 3 && first[1] == "version") {
      log.library = first[0];
      log.version = first.back();
      next();
    }
    log.experiment = after("Experiment ");
    if (const auto t = tokens(peek());
        t.size() == 3 && t[1] == "experiment" && t[2] == "properties") {
      const int n = count(next(), " experiment properties");
      for (int i = 0; i < n; ++i) {
        const std::string line = next();
        const auto eq = line.find(" = ");
        if (eq == std::string::npos || line.substr(0, eq).find(' ') == std::string::npos) {
          fail("expected an experiment property 'name TYPE = value'");
        }
        log.experiment_properties.emplace_back(line.substr(0, eq), line.substr(eq + 3));
      }
    }
    log.host = after("Running on ");
    log.date = after("Starting at ");
    log.setup = block(true);
    if (peek() == "<<<|") log.cpu = block(false);
    log.seed = before(" is the random seed");
    log.time_limit = real(before(" seconds per run"));
    log.memory_limit = real(before(" MB per run"));
    const std::string per_planner = " runs per planner";
    if (peek().size() > per_planner.size() &&
        peek().compare(peek().size() - per_planner.size(), per_planner.size(), per_planner) == 0) {
      log.run_count = count(next(), " runs per planner");
    }
    log.total_time = real(before(" seconds spent to collect the data"));
    const std::string enums = next();
    const int n_enums = enums == "1 enum type" ? 1 : count(enums, " enum types");
    for (int i = 0; i < n_enums; ++i) {
      std::vector<std::string> e;
      std::stringstream s(next());
      std::string part;
      while (std::getline(s, part, '|')) e.push_back(part);
      if (e.size() < 2) fail("expected an enum 'name|value 0|value 1|…'");
      log.enums.push_back(e);
    }
    const int planners = count(next(), " planners");
    for (int i = 0; i < planners; ++i) log.planners.push_back(planner());
    if (at_ < lines_.size()) fail("expected the end of the log after the last planner");
    return log;
  }

 private:
  OmplLog::Planner planner() {
    OmplLog::Planner p;
    p.name = next();
    if (p.name.empty()) fail("expected a planner's name");
    const int common = count(next(), " common properties");
    for (int i = 0; i < common; ++i) {
      const std::string line = next();
      const auto eq = line.find(" = ");
      if (eq == std::string::npos) fail("expected a common property 'name = value'");
      p.common.emplace_back(line.substr(0, eq), line.substr(eq + 3));
    }
    const int properties = count(next(), " properties for each run");
    for (int i = 0; i < properties; ++i) {
      p.properties.push_back(next());
      if (tokens(p.properties.back()).size() < 2) fail("expected a property 'name TYPE'");
    }
    const int runs = count(next(), " runs");
    for (int i = 0; i < runs; ++i) {
      const std::string line = next();
      std::vector<std::string> values;
      std::size_t start = 0;
      for (std::size_t sep; (sep = line.find("; ", start)) != std::string::npos; start = sep + 2) {
        values.push_back(line.substr(start, sep - start));
      }
      if (start != line.size() || values.size() != p.properties.size()) {
        fail("expected " + std::to_string(p.properties.size()) +
             " values each followed by '; ', got " + std::to_string(values.size()));
      }
      p.runs.push_back(values);
    }
    const std::string after_runs = next();
    if (after_runs == ".") return p;
    const int progress = count(after_runs, " progress properties for each run");
    for (int i = 0; i < progress; ++i) p.progress_properties.push_back(next());
    const int progress_runs = count(next(), " runs");
    if (progress_runs > runs) fail("more progress runs than runs");
    for (int i = 0; i < progress_runs; ++i) {
      const std::string line = next();
      std::vector<std::vector<std::string>> points;
      std::stringstream points_text(line);
      std::string point;
      while (std::getline(points_text, point, ';')) {
        std::vector<std::string> values;
        std::size_t start = 0;
        for (std::size_t sep; (sep = point.find(',', start)) != std::string::npos;
             start = sep + 1) {
          values.push_back(point.substr(start, sep - start));
        }
        if (start != point.size() || values.size() != p.progress_properties.size()) {
          fail("expected " + std::to_string(p.progress_properties.size()) +
               " progress values each followed by ',' in every ';'-ended time point");
        }
        points.push_back(values);
      }
      if (!line.empty() && line.back() != ';')
        fail("expected the run's last time point to end with ';'");
      p.progress.push_back(points);
    }
    if (next() != ".") fail("expected '.' after a planner's runs");
    return p;
  }

  const std::string& peek() const {
    static const std::string none;
    return at_ < lines_.size() ? lines_[at_] : none;
  }
  std::string next() {
    if (at_ >= lines_.size()) {
      ++at_;
      fail("the log ends early");
    }
    return lines_[at_++];
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError({file_, static_cast<int>(std::min(at_, lines_.size() + 1)), 0},
                     "not an OMPL benchmark log: " + message);
  }
  static std::vector<std::string> tokens(const std::string& line) {
    std::vector<std::string> t;
    std::stringstream s(line);
    std::string w;
    while (s >> w) t.push_back(w);
    return t;
  }
  std::string after(const std::string& prefix) {
    const std::string line = next();
    if (line.rfind(prefix, 0) != 0 || line.size() == prefix.size()) {
      fail("expected a line '" + prefix + "…'");
    }
    return line.substr(prefix.size());
  }
  std::string before(const std::string& suffix) {
    const std::string line = next();
    if (line.size() <= suffix.size() ||
        line.compare(line.size() - suffix.size(), suffix.size(), suffix) != 0) {
      fail("expected a line '… " + suffix.substr(1) + "'");
    }
    return line.substr(0, line.size() - suffix.size());
  }
  int count(const std::string& line, const std::string& suffix) {
    const auto space = line.find(' ');
    char* end = nullptr;
    const long n = std::strtol(line.c_str(), &end, 10);
    if (space == std::string::npos || end != line.c_str() + space || n < 0 ||
        line.substr(space) != suffix) {
      --at_;
      fail("expected a line 'N" + suffix + "'");
    }
    return static_cast<int>(n);
  }
  double real(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) {
      --at_;
      fail("expected a number, got '" + text + "'");
    }
    return v;
  }
  // "<<<|", lines, "|>>>"; the text between, each line with its newline.
  std::string block(bool required) {
    if (peek() != "<<<|") {
      if (required) fail("expected '<<<|' to open a block");
      return "";
    }
    next();
    std::string text;
    for (std::string line = next(); line != "|>>>"; line = next()) text += line + "\n";
    return text;
  }

  std::vector<std::string> lines_;
  std::size_t at_ = 0;
  std::string file_;
};

}  // namespace

std::string omplBenchmarkLog(const std::vector<BenchRun>& all, const std::string& problem) {
  std::vector<BenchRun> runs;
  for (const BenchRun& r : all) {
    if (r.problem == problem) runs.push_back(r);
  }
  if (runs.empty()) throw std::invalid_argument("no runs of problem " + problem);
  std::vector<std::string> labels;
  std::map<std::string, std::vector<const BenchRun*>> by_label;
  double limit = 0, total = 0;
  std::string date;
  std::size_t most = 0;
  for (const BenchRun& r : runs) {
    if (!by_label.count(r.planner)) labels.push_back(r.planner);
    by_label[r.planner].push_back(&r);
    most = std::max(most, by_label[r.planner].size());
    limit = std::max(limit, r.time_limit);
    total += r.seconds;
    if (!r.date.empty() && (date.empty() || r.date < date)) date = r.date;
  }
  const BenchRun& first = runs.front();
  const std::string version = distinct(runs, &Provenance::fdit_version, ",");
  const std::string campaign = first.campaign.empty() ? "bench" : first.campaign;

  std::ostringstream out;
  out << "fdit version " << (version.empty() ? "unknown" : version) << "\n";
  out << "Experiment " << campaign << "-" << problem << "\n";
  const std::vector<std::pair<std::string, std::string>> properties = {
      {"campaign VARCHAR(128)", campaign},
      {"campaign_id VARCHAR(16)", first.campaign_id.empty() ? "none" : first.campaign_id},
      {"problem VARCHAR(128)", problem},
      {"batches INTEGER", std::to_string(first.batches)},
      {"fdit_commit VARCHAR(64)", distinct(runs, &Provenance::fdit_commit, ",")},
      {"ompl_version VARCHAR(32)", distinct(runs, &Provenance::ompl_version, ",")}};
  out << properties.size() << " experiment properties\n";
  for (const auto& [k, v] : properties) out << k << " = " << (v.empty() ? "unknown" : v) << "\n";
  const std::string hosts = distinct(runs, &Provenance::host, ",");
  out << "Running on " << (hosts.empty() ? "UNKNOWN" : hosts) << "\n";
  out << "Starting at " << logDate(date) << "\n";
  out << "<<<|\n"
      << "fdit bench campaign " << campaign << ", problem " << problem << ": " << runs.size()
      << " runs, each its own `fdit plan` process, run N with seed N";
  if (first.batches) out << ", stopped after " << first.batches << " batches";
  out << ".\nPlanners (label = planner:overrides):";
  for (const std::string& label : labels) {
    const BenchRun& r = *by_label[label].front();
    out << " " << label << " = " << (r.planner_name.empty() ? label : r.planner_name);
    for (std::size_t i = 0; i < r.overrides.size(); ++i) {
      out << (i ? "," : ":") << r.overrides[i].first << "=" << r.overrides[i].second;
    }
    out << ";";
  }
  out << "\n|>>>\n";
  const std::string cpus = distinct(runs, &Provenance::cpu, "\n");
  out << "<<<|\n" << (cpus.empty() ? "unknown" : cpus) << "\n|>>>\n";
  out << first.seed << " is the random seed\n";
  out << num(limit) << " seconds per run\n";
  out << "0 MB per run\n";
  out << most << " runs per planner\n";
  out << num(total) << " seconds spent to collect the data\n";
  out << "1 enum type\nstatus";
  for (const char* s : kStatusNames) out << "|" << s;
  out << "\n" << labels.size() << " planners\n";
  for (const std::string& label : labels) plannerBlock(out, label, by_label[label]);
  return out.str();
}

std::vector<std::string> writeOmplLogs(const std::vector<BenchRun>& runs,
                                       const std::string& prefix) {
  std::vector<std::string> problems;
  for (const BenchRun& r : runs) {
    if (std::find(problems.begin(), problems.end(), r.problem) == problems.end()) {
      problems.push_back(r.problem);
    }
  }
  std::vector<std::string> paths;
  for (const std::string& problem : problems) {
    OutputFile out(prefix + problem + ".log");
    out.stream() << omplBenchmarkLog(runs, problem);
    out.commit();
    paths.push_back(out.path());
  }
  return paths;
}

OmplLog parseOmplLog(const std::string& text, const std::string& file_label) {
  return LogReader(text, file_label).read();
}

OmplLog readOmplLog(const std::string& path) {
  return parseOmplLog(readBoundedFile(path, "the log", Limit::kRunsBytes), path);
}

}  // namespace fdit::bench
