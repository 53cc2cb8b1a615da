// The scene parser on any text: `fdit scene check` and `fdit plan --scene` read it this way.
// Seeds: scenes/*.yaml.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fdit/scene/scene_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fdit::fuzz::expectCleanRefusal([&] {
    const fdit::scene::Scene s = fdit::scene::loadSceneText(text, "fuzz.yaml");
    // What a trace embeds must read back (a trace header's scene_yaml).
    fdit::scene::loadSceneText(fdit::scene::sceneToYaml(s), "written-back.yaml");
  });
  return 0;
}
