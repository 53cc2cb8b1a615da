#include "fdit/bench/machine.h"

#include <unistd.h>

#include <fstream>
#include <thread>

namespace fdit::bench {

std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "unknown";
  return name;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  while (model.empty() && std::getline(in, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    model = line.substr(line.find_first_not_of(" \t", colon + 1));
  }
  if (model.empty()) model = "unknown";
  const unsigned cpus = std::thread::hardware_concurrency();
  if (cpus > 0) model += " (" + std::to_string(cpus) + (cpus == 1 ? " CPU)" : " CPUs)");
  return model;
}

std::string utcDate(std::time_t when) {
  std::tm utc{};
  gmtime_r(&when, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

}  // namespace fdit::bench
