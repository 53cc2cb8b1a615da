// The gallery recipe parser on any text: everything `fdit gallery` checks before it runs
// anything (keys, values, panels, the scenes a recipe names). The recipe sits in a folder
// beside scenes/, as gallery/ does. Seeds: gallery/*.yaml.

#include <cstddef>
#include <cstdint>

#include "fdit/viz/gallery/recipe.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fdit::fuzz::writeInput("recipe.yaml", data, size);
  fdit::fuzz::expectCleanRefusal([&] { fdit::viz::gallery::loadRecipes(path); });
  return 0;
}
