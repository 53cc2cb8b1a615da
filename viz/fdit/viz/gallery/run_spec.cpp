#include "fdit/viz/gallery/run_spec.h"

#include <filesystem>

#include "fdit/common/content_hash.h"
#include "fdit/common/input_file.h"
#include "fdit/viz/render/option_text.h"

namespace fdit::viz::gallery {

std::string cacheKey(const RunSpec& r) {
  // Every field that changes the run; the version too, since the planner may change with it.
  std::string text = "fdit " FDIT_VERSION "\nscene " +
                     contentHash(readInputFile(r.scene, "the scene file")) + "\ninstance " +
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
  std::vector<std::string> a{"plan", "--scene", r.scene};
  if (r.instance) a.insert(a.end(), {"--instance", std::to_string(r.instance)});
  a.insert(a.end(), {"--planner", r.planner, "--seed", std::to_string(r.seed), "--batches",
                     std::to_string(r.batches), "--time", formatNumber(r.time)});
  for (const auto& [name, value] : r.sets) a.insert(a.end(), {"--set", name + "=" + value});
  a.insert(a.end(), {"--trace", files.trace});
  if (r.detail != "full") a.insert(a.end(), {"--trace-detail", r.detail});
  if (!files.path.empty()) a.insert(a.end(), {"--path", files.path});
  return a;
}

}  // namespace fdit::viz::gallery
