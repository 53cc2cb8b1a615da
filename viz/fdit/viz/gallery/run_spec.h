#pragma once

// One planner run a gallery figure draws: everything `fdit plan` needs to repeat it exactly.
// With --batches the run is the same on every machine, so its trace can be cached under a key
// made of the spec and the scene file's bytes.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fdit::viz::gallery {

struct RunSpec {
  std::string scene;  // path relative to the working directory (as the commands use it)
  int instance = 0;   // 0: the scene's default
  std::string planner = "fdit";
  std::uint32_t seed = 1;
  unsigned batches = 0;  // required (> 0) in a recipe: it is what makes the run repeatable
  double time = 60;      // seconds; a bound that should never be reached before `batches`
  std::string detail = "full";
  std::vector<std::pair<std::string, std::string>> sets;  // --set name=value, in recipe order
  bool path = false;  // also write the solution path (`fdit plan --path`), for kinds that draw it
};

// What a run leaves behind for its panels: the trace, and the path file when the spec asks.
struct RunFiles {
  std::string trace;
  std::string path;  // empty unless RunSpec::path
};

// 16 hex digits: the spec and the scene file's content (InputError if it cannot be read).
std::string cacheKey(const RunSpec& spec);
// "corridor-2d-fdit-s7-b2-<key>.fdtrace": readable and unique.
std::string traceFileName(const RunSpec& spec);
// The run's files in `folder`: the trace, and "<trace>.path" when it writes a path.
RunFiles runFiles(const RunSpec& spec, const std::string& folder);
// The arguments after `fdit` that make the run and write its files.
std::vector<std::string> planArguments(const RunSpec& spec, const RunFiles& files);

}  // namespace fdit::viz::gallery
