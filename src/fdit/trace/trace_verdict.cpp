#include "fdit/trace/trace_verdict.h"

#include <sstream>

namespace fdit::trace {

std::string traceVerdict(const std::string& file, const TraceReader& reader,
                         const TraceIndex& index) {
  std::ostringstream what;
  what << index.records() << " records (";
  for (int t = 1; t < kEventTypeCount; ++t) {
    what << (t > 1 ? ", " : "") << index.count(static_cast<EventType>(t)) << " "
         << typeName(static_cast<EventType>(t));
  }
  what << ")";
  std::ostringstream line;
  if (index.truncated()) {
    line << file << ": truncated after byte " << index.truncatedAt()
         << (reader.compressed() ? " of the decompressed data" : "") << "; the " << what.str()
         << " before the cut are valid";
  } else {
    line << file << ": valid " << reader.header().schema << ", " << what.str();
  }
  return line.str();
}

}  // namespace fdit::trace
