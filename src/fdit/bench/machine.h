#pragma once

// Facts about the machine a run is made on, for the records: its host name, its CPU model and
// the date in UTC.

#include <ctime>
#include <string>

namespace fdit::bench {

// gethostname(), or "unknown".
std::string hostName();
// The first "model name" of /proc/cpuinfo (the processor's marketing name), with its number
// of logical CPUs: "AMD EPYC 7B13 (2 CPUs)"; "unknown" where the system does not say.
std::string cpuModel();
// ISO 8601 in UTC, to the second: "2024-05-01T12:34:56Z".
std::string utcDate(std::time_t when);

}  // namespace fdit::bench
