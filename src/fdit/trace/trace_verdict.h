#pragma once

// What `fdit trace validate` says of a trace it read to the end or to a cut, as one line:
// "FILE: valid fdit-trace/1, 812 records (...)" or "FILE: truncated after byte N ...; the 640
// records (...) before the cut are valid". The inspector's web page shows the same line for
// a cut trace. (A damaged one never gets here: reading it throws InputError, whose text both
// print.)

#include <string>

#include "fdit/trace/trace_index.h"

namespace fdit::trace {

// `file` as the message names it; `index` built over the whole of `reader`'s trace.
std::string traceVerdict(const std::string& file, const TraceReader& reader,
                         const TraceIndex& index);

}  // namespace fdit::trace
