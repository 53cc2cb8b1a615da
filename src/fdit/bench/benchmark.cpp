#include "fdit/bench/benchmark.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "fdit/common/infinity.h"
#include "fdit/common/usage_error.h"

namespace fdit::bench {

PlannerSpec parsePlannerSpec(const std::string& spec) {
  PlannerSpec p;
  std::string rest = spec;
  const auto eq = rest.find('=');
  const auto colon = rest.find(':');
  if (eq != std::string::npos && (colon == std::string::npos || eq < colon)) {
    p.label = rest.substr(0, eq);
    rest = rest.substr(eq + 1);
  }
  const auto c = rest.find(':');
  p.planner = rest.substr(0, c);
  if (c != std::string::npos) {
    std::stringstream list(rest.substr(c + 1));
    std::string item;
    while (std::getline(list, item, ',')) {
      const auto e = item.find('=');
      if (e == std::string::npos || e == 0) {
        throw UsageError("planner spec '" + spec + "': expected name=value, got '" + item + "'");
      }
      p.parameters.emplace_back(item.substr(0, e), item.substr(e + 1));
    }
  }
  if (p.planner.empty()) throw UsageError("planner spec '" + spec + "' names no planner");
  if (p.label.empty()) p.label = p.planner;
  return p;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::vector<BenchRow> summarise(const std::vector<BenchRun>& runs) {
  std::vector<BenchRow> rows;
  std::map<std::pair<std::string, std::string>, std::size_t> at;
  std::vector<std::vector<double>> t, ci, cf;
  for (const BenchRun& r : runs) {
    const auto key = std::make_pair(r.problem, r.planner);
    auto it = at.find(key);
    if (it == at.end()) {
      it = at.emplace(key, rows.size()).first;
      rows.push_back({r.problem, r.planner, 0, 0, {}, {}, {}});
      t.emplace_back();
      ci.emplace_back();
      cf.emplace_back();
    }
    BenchRow& row = rows[it->second];
    ++row.runs;
    // An unsolved run counts as inf (the report's convention, table_report.h): a row that
    // solves less has the higher median, and none when half or more are unsolved.
    const auto value = [&](const std::optional<double>& v) {
      return r.solved && v ? *v : kInfinity;
    };
    if (r.solved) ++row.solved;
    t[it->second].push_back(value(r.t_init));
    ci[it->second].push_back(value(r.c_init));
    cf[it->second].push_back(value(r.c_final));
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].t_init = median(t[i]);
    rows[i].c_init = median(ci[i]);
    rows[i].c_final = median(cf[i]);
  }
  return rows;
}

std::string benchTable(const std::vector<BenchRow>& rows, const std::string& baseline,
                       const std::string& candidate) {
  auto num = [](const std::optional<double>& v, const char* format) {
    if (!v || !std::isfinite(*v)) return std::string(v ? "inf" : "-");
    char buf[32];
    std::snprintf(buf, sizeof buf, format, *v);
    return std::string(buf);
  };
  std::map<std::string, std::optional<double>> base_cost, cand_cost;
  for (const BenchRow& r : rows) {
    if (r.planner == baseline) base_cost[r.problem] = r.c_init;
    if (r.planner == candidate) cand_cost[r.problem] = r.c_init;
  }
  std::ostringstream s;
  s << "| problem | planner | success | t_init (s) | c_init | c_final | c_init gain vs " << baseline
    << " |\n|---|---|---|---|---|---|---|\n";
  for (const BenchRow& r : rows) {
    std::string gain = "";
    if (r.planner == candidate && base_cost[r.problem] && cand_cost[r.problem] &&
        std::isfinite(*base_cost[r.problem]) && std::isfinite(*cand_cost[r.problem])) {
      gain = num(100.0 * (*base_cost[r.problem] - *cand_cost[r.problem]) / *base_cost[r.problem],
                 "%+.1f %%");
    }
    s << "| " << r.problem << " | " << r.planner << " | " << r.solved << "/" << r.runs << " | "
      << num(r.t_init, "%.4f") << " | " << num(r.c_init, "%.4f") << " | " << num(r.c_final, "%.4f")
      << " | " << gain << " |\n";
  }
  return s.str();
}

}  // namespace fdit::bench
