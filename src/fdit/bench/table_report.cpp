#include "fdit/bench/table_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "fdit/common/infinity.h"

namespace fdit::bench {
namespace {

// An unsolved run's value is +inf (the header's convention).
double valueOf(const BenchRun& r, const std::optional<double>& v) {
  return r.solved && v ? *v : kInfinity;
}

std::string specOf(const BenchRun& r) {
  std::string s = r.planner_name.empty() ? r.planner : r.planner_name;
  for (std::size_t i = 0; i < r.overrides.size(); ++i) {
    s += (i ? "," : ":") + r.overrides[i].first + "=" + r.overrides[i].second;
  }
  return s;
}

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string estimate(const MedianEstimate& m, bool interval) {
  if (!interval) return number(m.median);
  return number(m.median) + " [" + number(m.lower) + ", " + number(m.upper) + "]";
}

std::string pValue(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", p);
  return buf;
}

std::string gainCell(const Comparison& c) {
  std::string s = "-";
  if (c.gain) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%+.1f %%", *c.gain);
    s = buf;
  }
  return s + " (p " + pValue(c.test.p) + ")";
}

// Seconds since the epoch of an ISO 8601 UTC stamp ("2026-12-17T07:19:28Z"); nullopt if not.
std::optional<double> epochOf(const std::string& date) {
  std::tm tm{};
  std::istringstream in(date);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  if (in.fail()) return std::nullopt;
  return static_cast<double>(timegm(&tm));
}

std::string stampOf(double epoch) {
  const std::time_t t = static_cast<std::time_t>(std::llround(epoch));
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string duration(double seconds) {
  const long s = std::lround(seconds);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

std::string joined(const std::set<std::string>& values) {
  std::string s;
  for (const std::string& v : values) s += (s.empty() ? "" : "; ") + (v.empty() ? "?" : v);
  return s;
}

void provenance(std::ostream& s, const std::vector<BenchRun>& runs) {
  std::set<std::string> campaigns, commits, versions, hosts, cpus, ompl;
  std::map<std::string, int> statuses;
  std::optional<double> first, last;
  for (const BenchRun& r : runs) {
    if (!r.campaign.empty()) campaigns.insert(r.campaign + " (id " + r.campaign_id + ")");
    commits.insert(r.provenance.fdit_commit);
    versions.insert(r.provenance.fdit_version);
    hosts.insert(r.provenance.host);
    cpus.insert(r.provenance.cpu);
    ompl.insert(r.provenance.ompl_version);
    if (r.status != run_status::kOk) ++statuses[r.status];
    if (const auto start = epochOf(r.date)) {
      first = first ? std::min(*first, *start) : *start;
      last = last ? std::max(*last, *start + r.seconds) : *start + r.seconds;
    }
  }
  s << "- Runs: " << runs.size();
  if (!campaigns.empty()) s << " of campaign " << joined(campaigns);
  s << "\n- Made by fdit " << joined(versions) << " at commit " << joined(commits) << ", OMPL "
    << joined(ompl) << "\n- Machine: " << joined(hosts) << ", " << joined(cpus) << "\n";
  if (first) {
    s << "- First run started " << stampOf(*first) << ", last ended " << stampOf(*last) << ": "
      << duration(*last - *first) << " (h:mm:ss) wall clock\n";
  }
  if (!statuses.empty()) {
    s << "- Runs that did not end with a result (unsolved here):";
    for (const auto& [status, n] : statuses) s << " " << n << " " << status;
    s << "\n";
  }
}

}  // namespace

std::vector<ReportRow> reportRows(const std::vector<BenchRun>& runs, const ReportOptions& options) {
  struct Cell {
    ReportRow row;
    std::vector<double> t, ci, cf;
    std::map<unsigned, double> by_seed;  // c_init by seed, for the comparisons
  };
  std::vector<Cell> cells;
  std::map<std::pair<std::string, std::string>, std::size_t> at;
  for (const BenchRun& r : runs) {
    const auto key = std::make_pair(r.problem, r.planner);
    auto it = at.find(key);
    if (it == at.end()) {
      it = at.emplace(key, cells.size()).first;
      cells.emplace_back();
      cells.back().row.problem = r.problem;
      cells.back().row.label = r.planner;
      cells.back().row.spec = specOf(r);
    }
    Cell& c = cells[it->second];
    c.row.time_limit = std::max(c.row.time_limit, r.time_limit);
    ++c.row.runs;
    if (r.solved) ++c.row.solved;
    if (r.status != run_status::kOk) ++c.row.not_ok;
    c.t.push_back(valueOf(r, r.t_init));
    c.ci.push_back(valueOf(r, r.c_init));
    c.cf.push_back(valueOf(r, r.c_final));
    c.by_seed.emplace(r.seed, c.ci.back());
  }
  // Problems in first-seen order, each problem's rows in first-seen order.
  std::vector<std::string> problems;
  for (const Cell& c : cells) {
    if (std::find(problems.begin(), problems.end(), c.row.problem) == problems.end()) {
      problems.push_back(c.row.problem);
    }
  }
  std::vector<ReportRow> rows;
  for (const std::string& problem : problems) {
    for (Cell& c : cells) {
      if (c.row.problem != problem) continue;
      ReportRow row = c.row;
      row.interval = medianInterval(c.ci.size(), options.confidence).has_value();
      row.t_init = medianWithInterval(c.t, options.confidence);
      row.c_init = medianWithInterval(c.ci, options.confidence);
      row.c_final = medianWithInterval(c.cf, options.confidence);
      for (const std::string& baseline : options.baselines) {
        const auto b = at.find({problem, baseline});
        if (b == at.end() || baseline == row.label) continue;
        const auto& base_seeds = cells[b->second].by_seed;
        std::vector<double> mine, theirs;
        for (const auto& [seed, value] : c.by_seed) {
          const auto other = base_seeds.find(seed);
          if (other == base_seeds.end()) continue;
          mine.push_back(value);
          theirs.push_back(other->second);
        }
        Comparison cmp;
        cmp.baseline = baseline;
        cmp.pairs = mine.size();
        cmp.test = mannWhitneyU(mine, theirs);
        if (!mine.empty()) {
          cmp.row_median = median(mine);
          cmp.base_median = median(theirs);
          if (std::isfinite(cmp.row_median) && std::isfinite(cmp.base_median) &&
              cmp.base_median > 0) {
            cmp.gain = 100 * (cmp.base_median - cmp.row_median) / cmp.base_median;
          }
        }
        row.against.push_back(cmp);
      }
      rows.push_back(row);
    }
  }
  return rows;
}

std::string reportMarkdown(const std::vector<BenchRun>& runs, const ReportOptions& options) {
  const std::vector<ReportRow> rows = reportRows(runs, options);
  std::string title = options.title;
  if (title.empty())
    title = runs.empty() || runs.front().campaign.empty() ? "Benchmark" : runs.front().campaign;
  std::ostringstream s;
  const int percent = static_cast<int>(std::lround(100 * options.confidence));
  s << "# " << title << "\n\n";
  provenance(s, runs);
  s << "\nEach cell is a median over the row's runs with its nonparametric " << percent
    << " % interval [low, high] (order statistics; none where the runs are too few). An "
       "unsolved run counts as t_init = c_init = c_final = inf, so the median is inf when half "
       "of the runs or more are unsolved. \"vs B\" is the row's median c_init against row B's on "
       "the seeds both have (run N has seed N): 100 (B − row) / B in %, positive when the row's "
       "first solutions are cheaper, and the two-sided Mann–Whitney p of the two samples "
       "(normal approximation with tie and continuity corrections; unsolved runs tie at inf).\n";

  std::vector<std::string> problems, labels;
  for (const ReportRow& r : rows) {
    if (std::find(problems.begin(), problems.end(), r.problem) == problems.end()) {
      problems.push_back(r.problem);
    }
    if (std::find(labels.begin(), labels.end(), r.label) == labels.end()) {
      labels.push_back(r.label);
    }
  }
  auto rowOf = [&](const std::string& problem, const std::string& label) -> const ReportRow* {
    for (const ReportRow& r : rows) {
      if (r.problem == problem && r.label == label) return &r;
    }
    return nullptr;
  };

  for (const std::string& baseline : options.baselines) {
    s << "\n## c_init against " << baseline << ": change of the median in % (p)\n\n| row |";
    for (const std::string& p : problems) s << " " << p << " |";
    s << "\n|---|";
    for (std::size_t i = 0; i < problems.size(); ++i) s << "---|";
    s << "\n";
    for (const std::string& label : labels) {
      if (label == baseline) continue;
      s << "| " << label << " |";
      for (const std::string& p : problems) {
        std::string cell = "";
        if (const ReportRow* r = rowOf(p, label)) {
          for (const Comparison& c : r->against) {
            if (c.baseline == baseline) cell = gainCell(c);
          }
        }
        s << " " << cell << " |";
      }
      s << "\n";
    }
  }

  for (const std::string& problem : problems) {
    double limit = 0;
    for (const ReportRow& r : rows) {
      if (r.problem == problem) limit = std::max(limit, r.time_limit);
    }
    s << "\n## " << problem << " (time limit " << number(limit) << " s)\n\n"
      << "| row | spec | solved | t_init (s) | c_init | c_final |";
    for (const std::string& b : options.baselines) s << " vs " << b << " |";
    s << "\n|---|---|---|---|---|---|";
    for (std::size_t i = 0; i < options.baselines.size(); ++i) s << "---|";
    s << "\n";
    for (const ReportRow& r : rows) {
      if (r.problem != problem) continue;
      s << "| " << r.label << " | `" << r.spec << "` | " << r.solved << "/" << r.runs;
      if (r.not_ok) s << " (" << r.not_ok << " not ok)";
      s << " | " << estimate(r.t_init, r.interval) << " | " << estimate(r.c_init, r.interval)
        << " | " << estimate(r.c_final, r.interval) << " |";
      for (const std::string& b : options.baselines) {
        std::string cell = "";
        for (const Comparison& c : r.against) {
          if (c.baseline == b) cell = gainCell(c);
        }
        s << " " << cell << " |";
      }
      s << "\n";
    }
  }
  return s.str();
}

}  // namespace fdit::bench
