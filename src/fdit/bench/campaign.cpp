#include "fdit/bench/campaign.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "fdit/common/command_path.h"
#include "fdit/common/content_hash.h"
#include "fdit/common/limits.h"
#include "fdit/common/usage_error.h"
#include "fdit/common/value_text.h"
#include "fdit/common/yaml_access.h"
#include "fdit/scene/scene_file.h"

namespace fdit::bench {
namespace fs = std::filesystem;
namespace {

bool isLabel(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || c == '.' || c == '+';
  });
}

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// As --time-scale: a scale beyond it is a typo, not a plan.
constexpr double kMaxTimeScale = 1000;
// Samples of one run's cost over time (`cost_over_time` in its row): a row stays a few MB.
constexpr double kMaxCostSamples = 100000;

// The most runs one campaign may list: its run list is built whole (and a runs file of a
// million rows is already more than a machine plans in a week).
constexpr std::uint64_t kMaxCampaignRuns = 1000000;

// "" when the campaign's runs fit the limit, else why not.
std::string tooManyRuns(const Campaign& c) {
  std::uint64_t total = 0;
  for (std::size_t p = 0; p < c.problems.size(); ++p) {
    for (std::size_t q = 0; q < c.planners.size(); ++q) total += c.runsOf(p, q);
  }
  if (total <= kMaxCampaignRuns) return "";
  return "the campaign lists " + std::to_string(total) + " runs (problems x planners x runs), " +
         "above the limit of " + std::to_string(kMaxCampaignRuns) +
         " runs of one campaign; lower runs or split it";
}

// "" when one run of a problem with this time limit is something the campaign can make and
// record, else why not: the child's --time stops at kMaxTimeLimit, and its cost over time is
// sampled every progress_interval into the run's row.
std::string runCost(const std::string& problem, double time_limit, double progress_interval) {
  if (time_limit > scene::kMaxTimeLimit) {
    return "problem " + problem + ": its time limit after the time scale is " +
           formatReal(time_limit) + " s, above the " + formatReal(scene::kMaxTimeLimit) +
           " s a run may take";
  }
  const double samples = time_limit / progress_interval;
  if (samples > kMaxCostSamples) {
    return "problem " + problem + ": progress_interval " + formatReal(progress_interval) +
           " s over its time limit of " + formatReal(time_limit) + " s samples a run's cost " +
           formatReal(std::ceil(samples)) + " times, above the limit of " +
           formatReal(kMaxCostSamples) + " a run; raise progress_interval to at least " +
           formatReal(time_limit / kMaxCostSamples) + " s";
  }
  return "";
}

int runCount(const YamlAccess& y, const YAML::Node& node, const std::string& what) {
  const long n = y.integer(node, what);
  if (n < 1 || n > 1000000) y.fail(node, "expected " + what + " from 1 to 1000000");
  return static_cast<int>(n);
}

class CampaignReader {
 public:
  CampaignReader(const std::string& path, const CampaignOverrides& overrides)
      : y_(path), base_(fs::path(path).parent_path()), overrides_(overrides) {}

  Campaign read() {
    const YAML::Node root = y_.parse(readBoundedFile(y_.file(), "the campaign file"));
    y_.requireMap(root, "the campaign");
    y_.checkKeys(root,
                 {"name", "runs", "time_scale", "batches", "progress_interval", "timeout_margin",
                  "problems", "planners", "report"},
                 "the campaign");
    Campaign c;
    c.source = y_.file();
    c.name = y_.text(y_.require(root, "name", "the campaign"), "name");
    if (!isLabel(c.name)) {
      y_.fail(root["name"], "expected a campaign name of letters, digits, '-', '_', '.', '+'");
    }
    if (root["runs"]) c.runs = runCount(y_, root["runs"], "runs");
    if (root["time_scale"]) {
      c.time_scale = y_.positive(root["time_scale"], "time_scale");
      if (c.time_scale > kMaxTimeScale) {
        y_.fail(root["time_scale"], "expected a time_scale of at most " +
                                        formatReal(kMaxTimeScale) + " (as --time-scale)");
      }
    }
    if (root["batches"]) {
      const long b = y_.integer(root["batches"], "batches");
      if (b < 0 || b > 100000) y_.fail(root["batches"], "expected batches from 0 to 100000");
      c.batches = static_cast<unsigned>(b);
    }
    if (root["progress_interval"]) {
      c.progress_interval = y_.positive(root["progress_interval"], "progress_interval");
    }
    if (root["timeout_margin"]) {
      c.timeout_margin = y_.nonNegative(root["timeout_margin"], "timeout_margin");
      if (c.timeout_margin > scene::kMaxTimeLimit) {
        y_.fail(root["timeout_margin"], "expected a timeout_margin of at most " +
                                            formatReal(scene::kMaxTimeLimit) +
                                            " s (a longer one overflows the run's deadline)");
      }
    }
    if (overrides_.runs > 0) c.runs = overrides_.runs;
    if (overrides_.time_scale > 0) c.time_scale = overrides_.time_scale;
    if (overrides_.batches > 0) c.batches = overrides_.batches;

    const YAML::Node problems = y_.require(root, "problems", "the campaign");
    if (!problems.IsSequence() || problems.size() == 0) {
      y_.fail(problems, "expected problems to be a list of scene files");
    }
    for (const YAML::Node& p : problems) c.problems.push_back(problem(p, c));
    const YAML::Node planners = y_.require(root, "planners", "the campaign");
    if (!planners.IsSequence() || planners.size() == 0) {
      y_.fail(planners, "expected planners to be a list of planner specs");
    }
    for (const YAML::Node& p : planners) c.planners.push_back(planner(p, c));
    if (root["report"]) c.report = report(root["report"], c);
    const std::string too_many = tooManyRuns(c);
    if (!too_many.empty()) y_.fail(root, too_many);
    return c;
  }

 private:
  Problem problem(const YAML::Node& node, const Campaign& c) {
    // (A YAML::Node assigned to writes through to the node it refers to: hence no assignment.)
    const YAML::Node scene = node.IsMap() ? y_.require(node, "scene", "a problem") : node;
    Problem p;
    double limit = 0;
    std::string name;
    if (node.IsMap()) {
      y_.checkKeys(node, {"scene", "name", "time_limit", "runs"}, "a problem");
      if (node["name"]) name = y_.text(node["name"], "a problem's name");
      if (node["time_limit"]) limit = y_.positive(node["time_limit"], "time_limit");
      if (node["runs"]) p.runs = runCount(y_, node["runs"], "a problem's runs");
      if (overrides_.runs > 0) p.runs = 0;
    }
    p.scene_file = commandPath(base_, y_.text(scene, "a problem's scene file"));
    if (!isRegularFile(p.scene_file)) y_.fail(scene, "no scene file " + p.scene_file);
    const scene::Scene s = scene::loadSceneFile(p.scene_file);
    p.name = name.empty() ? s.name : name;
    if (!isLabel(p.name)) {
      y_.fail(node, "the problem's name '" + p.name +
                        "' is not of letters, digits, '-', '_', '.', '+'; give it a name:");
    }
    for (const Problem& q : c.problems) {
      if (q.name == p.name) y_.fail(node, "a second problem named " + p.name + "; rename one");
    }
    p.scene_hash = s.source_hash;
    p.time_limit = (limit > 0 ? limit : s.time_limit) * c.time_scale;
    const std::string cost = runCost(p.name, p.time_limit, c.progress_interval);
    if (!cost.empty()) y_.fail(node, cost);
    p.instance_count = s.instance_count;
    p.files = s.files;
    return p;
  }

  PlannerEntry planner(const YAML::Node& node, const Campaign& c) {
    PlannerEntry e;
    if (node.IsScalar()) {
      try {
        e.spec = parsePlannerSpec(node.Scalar());
      } catch (const UsageError& error) {
        y_.fail(node, error.what());
      }
    } else {
      y_.requireMap(node, "a planner (a spec label=planner:name=value,… or a mapping)");
      y_.checkKeys(node, {"label", "planner", "parameters", "runs"}, "a planner");
      e.spec.planner = y_.text(y_.require(node, "planner", "a planner"), "planner");
      e.spec.label = node["label"] ? y_.text(node["label"], "label") : e.spec.planner;
      if (const YAML::Node params = node["parameters"]) {
        y_.requireMap(params, "parameters");
        for (const auto& kv : params) {
          const std::string name = y_.key(kv.first, "parameters");
          e.spec.parameters.emplace_back(name, y_.text(kv.second, "parameter " + name));
        }
      }
      if (node["runs"] && overrides_.runs == 0) e.runs = runCount(y_, node["runs"], "runs");
    }
    if (!isLabel(e.spec.label)) {
      y_.fail(node, "expected a label of letters, digits, '-', '_', '.', '+', got '" +
                        e.spec.label + "'");
    }
    for (const PlannerEntry& q : c.planners) {
      if (q.spec.label == e.spec.label) {
        y_.fail(node, "a second planner labelled " + e.spec.label + "; give it a label");
      }
    }
    return e;
  }

  std::string label(const YAML::Node& node, const Campaign& c, const std::string& what) {
    const std::string l = y_.text(node, what);
    for (const PlannerEntry& e : c.planners) {
      if (e.spec.label == l) return l;
    }
    y_.fail(node, "no planner labelled '" + l + "' in this campaign");
  }

  ReportSettings report(const YAML::Node& node, const Campaign& c) {
    y_.requireMap(node, "report");
    y_.checkKeys(node, {"title", "baselines", "anchors"}, "report");
    ReportSettings r;
    if (node["title"]) r.title = y_.text(node["title"], "report.title");
    if (const YAML::Node b = node["baselines"]) {
      if (!b.IsSequence()) y_.fail(b, "expected report.baselines to be a list of labels");
      for (const YAML::Node& l : b) r.baselines.push_back(label(l, c, "a baseline"));
    }
    if (const YAML::Node a = node["anchors"]) {
      if (!a.IsSequence()) y_.fail(a, "expected report.anchors to be a list");
      for (const YAML::Node& entry : a) {
        y_.requireMap(entry, "an anchor set");
        y_.checkKeys(entry, {"file", "planners"}, "an anchor set");
        AnchorSet s;
        const YAML::Node file = y_.require(entry, "file", "an anchor set");
        s.file = commandPath(base_, y_.text(file, "anchor file"));
        if (!isRegularFile(s.file)) y_.fail(file, "no anchor file " + s.file);
        const YAML::Node planners = y_.require(entry, "planners", "an anchor set");
        y_.requireMap(planners, "an anchor set's planners (our label: their planner)");
        for (const auto& kv : planners) {
          s.planners.emplace_back(label(kv.first, c, "a label"),
                                  y_.text(kv.second, "an anchor planner"));
        }
        r.anchors.push_back(std::move(s));
      }
    }
    return r;
  }

  YamlAccess y_;
  fs::path base_;
  CampaignOverrides overrides_;
};

}  // namespace

int Campaign::runsOf(std::size_t problem, std::size_t planner) const {
  if (problems.at(problem).runs > 0) return problems[problem].runs;
  if (planners.at(planner).runs > 0) return planners[planner].runs;
  return runs;
}

int uniformRuns(const Campaign& c) {
  int n = 0;
  for (std::size_t p = 0; p < c.problems.size(); ++p) {
    for (std::size_t q = 0; q < c.planners.size(); ++q) {
      if (n && c.runsOf(p, q) != n) return 0;
      n = c.runsOf(p, q);
    }
  }
  return n;
}

Campaign withRuns(Campaign c, int runs) {
  c.runs = runs;
  for (Problem& p : c.problems) p.runs = 0;
  for (PlannerEntry& e : c.planners) e.runs = 0;
  return c;
}

std::string Campaign::id() const {
  std::ostringstream s;
  s << "fdit-campaign/1\n"
    << name << "\nbatches " << batches << "\ninterval " << exact(progress_interval) << "\n";
  for (const Problem& p : problems) {
    s << "problem " << p.name << " " << p.scene_hash << " " << exact(p.time_limit) << "\n";
  }
  for (const PlannerEntry& e : planners) {
    s << "planner " << e.spec.label << " " << e.spec.planner;
    for (const auto& [k, v] : e.spec.parameters) s << " " << k << "=" << v;
    s << "\n";
  }
  for (std::size_t p = 0; p < problems.size(); ++p) {
    for (std::size_t q = 0; q < planners.size(); ++q) s << runsOf(p, q) << " ";
  }
  return contentHash(s.str());
}

Campaign loadCampaignFile(const std::string& path, const CampaignOverrides& overrides) {
  return CampaignReader(path, overrides).read();
}

Campaign campaignOf(const std::vector<std::string>& scene_files,
                    const std::vector<PlannerSpec>& planners, int runs, double time_scale,
                    unsigned batches) {
  Campaign c;
  c.name = "bench";
  c.source = "the command line";
  c.runs = runs;
  c.time_scale = time_scale;
  c.batches = batches;
  for (const std::string& file : scene_files) {
    const scene::Scene s = scene::loadSceneFile(file);
    for (const Problem& q : c.problems) {
      if (q.name == s.name) throw UsageError("two scenes are named " + s.name + ": " + file);
    }
    c.problems.push_back(
        {s.name, file, s.source_hash, s.time_limit * time_scale, s.instance_count, 0, s.files});
    const std::string cost = runCost(s.name, c.problems.back().time_limit, c.progress_interval);
    if (!cost.empty()) throw UsageError(cost);
  }
  for (const PlannerSpec& spec : planners) {
    for (const PlannerEntry& e : c.planners) {
      if (e.spec.label == spec.label) {
        throw UsageError("two planner specs are labelled " + spec.label +
                         "; label one (label=planner:...)");
      }
    }
    c.planners.push_back({spec, 0});
  }
  const std::string too_many = tooManyRuns(c);
  if (!too_many.empty()) throw UsageError(too_many);
  return c;
}

std::vector<PlannedRun> runList(const Campaign& c) {
  int most = 0;
  for (std::size_t p = 0; p < c.problems.size(); ++p) {
    for (std::size_t q = 0; q < c.planners.size(); ++q) most = std::max(most, c.runsOf(p, q));
  }
  std::vector<PlannedRun> list;
  for (int r = 1; r <= most; ++r) {
    for (std::size_t p = 0; p < c.problems.size(); ++p) {
      for (std::size_t q = 0; q < c.planners.size(); ++q) {
        if (r > c.runsOf(p, q)) continue;
        PlannedRun run;
        run.index = list.size();
        run.problem = p;
        run.planner = q;
        run.run = r;
        run.seed = static_cast<unsigned>(r);
        const int count = c.problems[p].instance_count;
        run.instance = count ? (r - 1) % count + 1 : 0;
        list.push_back(run);
      }
    }
  }
  for (PlannedRun& run : list) run.of = list.size();
  return list;
}

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  auto number = [&](const std::string& s) -> std::size_t {
    const bool digits =
        std::all_of(s.begin(), s.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (s.empty() || s.size() > 6 || !digits) return 0;
    return static_cast<std::size_t>(std::stoul(s));
  };
  Shard s;
  if (slash != std::string::npos) {
    s.index = number(text.substr(0, slash));
    s.count = number(text.substr(slash + 1));
  }
  if (slash == std::string::npos || s.index < 1 || s.count < 1 || s.index > s.count) {
    throw UsageError("--shard expects i/N with 1 <= i <= N (e.g. 2/8), got '" + text + "'");
  }
  return s;
}

}  // namespace fdit::bench
