#include "fdit/viz/gallery/run_spec.h"

#include <filesystem>

#include "fdit/common/content_hash.h"
#include "fdit/common/limits.h"
#include "fdit/plan_protocol/plan_request.h"
#include "fdit/viz/render/option_text.h"

namespace fdit::viz::gallery {

std::string cacheKey(const RunSpec& r) {
  // Every field that changes the run; the version too, since the planner may change with it.
  std::string text = "fdit " FDIT_VERSION "\nscene " +
                     contentHash(readBoundedFile(r.scene, "the scene file")) + "\ninstance " +
                     std::to_string(r.instance) + "\nplanner " + r.planner + "\nseed " +
                     std::to_string(r.seed) + "\nbatches " + std::to_string(r.batches) + "\ntime " +
                     formatNumber(r.time) + "\ndetail " + r.detail + "\n";
  for (const auto& [name, value] : r.sets) text += "set " + name + "=" + value + "\n";
  if (r.path) text += "path\n";
  return contentHash(text);
}

std::string traceFileName(const RunSpec& r) {
  const std::string stem = std::filesystem::path(r.scene).stem().string();
  return stem + (r.instance ? "-i" + std::to_string(r.instance) : "") + "-" + r.planner + "-s" +
         std::to_string(r.seed) + "-b" + std::to_string(r.batches) + "-" +
         cacheKey(r).substr(0, 8) + ".fdtrace";
}

RunFiles runFiles(const RunSpec& spec, const std::string& folder) {
  RunFiles files;
  files.trace = (std::filesystem::path(folder) / traceFileName(spec)).string();
  if (spec.path) files.path = files.trace + ".path";
  return files;
}

std::vector<std::string> planArguments(const RunSpec& r, const RunFiles& files) {
  plan_protocol::PlanRequest request;
  request.scene = r.scene;
  request.instance = r.instance;
  request.planner = r.planner;
  request.seed = r.seed;
  request.batches = r.batches;
  request.time = r.time;
  request.settings = r.sets;
  request.trace = files.trace;
  request.trace_detail = r.detail;
  request.path = files.path;
  return plan_protocol::planArguments(request);
}

}  // namespace fdit::viz::gallery
