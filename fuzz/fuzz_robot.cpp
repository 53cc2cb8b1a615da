// A robot scene on any text, as `fdit scene check` reads one and as a trace header embeds it:
// the URDF inline (urdf_text), its joints, links and collision shapes, the world's boxes, the
// carried box, the bounds fitted to the joint limits, then a few states through the collision
// checker (what scene check's free-fraction estimate does) and the scene written back. The
// scene sits in the scratch folder, so `urdf: scenes/darko/darko.urdf` reads the shipped URDF.
// Seeds: darko-shelf as a trace embeds it (fuzz/corpus/robot).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fdit/common/rng.h"
#include "fdit/scene/scene_checkers.h"
#include "fdit/scene/scene_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const std::string label = fdit::fuzz::scratchFolder() + "/robot.yaml";
  fdit::fuzz::expectCleanRefusal([&] {
    const fdit::scene::Scene s = fdit::scene::loadSceneText(text, label);
    const auto checker = fdit::scene::makeStateChecker(s);
    fdit::StableRng rng(1);
    std::vector<double> q(s.dimension);
    for (int i = 0; i < 8; ++i) {
      for (std::size_t a = 0; a < s.dimension; ++a) q[a] = rng.uniform(s.lower[a], s.upper[a]);
      checker->isValid(q.data());
    }
    fdit::scene::loadSceneText(fdit::scene::sceneToYaml(s), "written-back.yaml");
  });
  return 0;
}
