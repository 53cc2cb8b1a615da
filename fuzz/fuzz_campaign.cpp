// The bench campaign parser on any text, as `fdit bench CAMPAIGN.yaml` reads it (and the run
// list it makes). The campaign sits in a folder beside scenes/, as bench/ does. Seeds:
// bench/*.yaml.

#include <cstddef>
#include <cstdint>

#include "fdit/bench/campaign.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fdit::fuzz::writeInput("campaign.yaml", data, size);
  fdit::fuzz::expectCleanRefusal([&] {
    const fdit::bench::Campaign c = fdit::bench::loadCampaignFile(path);
    fdit::bench::runList(c);
  });
  return 0;
}
