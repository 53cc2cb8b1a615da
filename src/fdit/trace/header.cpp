#include "fdit/trace/header.h"

#include <ctime>

#include "fdit/scene/scene_file.h"
#include "fdit_git_commit.h"  // FDIT_GIT_COMMIT, written before every build

namespace fdit::trace {

const char* toolVersion() {
  return FDIT_VERSION;
}
const char* gitCommit() {
  return FDIT_GIT_COMMIT;
}

Header makeHeader(const scene::Scene& scene, const RunSettings& run) {
  Header h;
  h.tool_version = toolVersion();
  h.git_commit = gitCommit();
  h.scene_path = scene.source_path;
  h.scene_hash = scene.source_hash;
  h.scene_yaml = scene::sceneToYaml(scene);
  h.scene_instance = scene.instance;
  h.planner = run.planner;
  h.parameters = run.parameters;
  h.seed = run.seed;
  h.dimension = static_cast<std::uint32_t>(scene.dimension);
  h.lower = scene.lower;
  h.upper = scene.upper;
  h.time_limit = run.time_limit;
  h.batch_limit = run.batch_limit;
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  h.start_time = buf;
  return h;
}

}  // namespace fdit::trace
