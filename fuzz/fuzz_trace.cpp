// The trace reader on any file, as `fdit trace validate` reads it (validate, info, render and
// inspect check every record alike): the encoding is found from the bytes, so one target
// covers JSON Lines and fdtrace, plain and zstd-compressed. Built a second time as
// fuzz_trace_zstd, which compresses each input first, so that the mutations reach the records
// inside a compressed trace rather than dying at its frame checksum. Seeds: small traces
// scripts/fuzz.sh plans, in every encoding.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fdit/trace/replay.h"
#include "fdit/trace/trace_reader.h"
#include "fuzz_support.h"

#ifdef FDIT_FUZZ_COMPRESS
#include <zstd.h>
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
#ifdef FDIT_FUZZ_COMPRESS
  // One compression context for the whole run: making one per input (what ZSTD_compress does)
  // cost more than the reading it prepares.
  static ZSTD_CCtx* const cctx = ZSTD_createCCtx();
  static std::vector<std::uint8_t> packed;
  packed.resize(ZSTD_compressBound(size));
  const std::size_t n = ZSTD_compressCCtx(cctx, packed.data(), packed.size(), data, size, 1);
  if (ZSTD_isError(n)) return 0;
  const std::string path = fdit::fuzz::writeInput("trace.zst", packed.data(), n);
#else
  const std::string path = fdit::fuzz::writeInput("trace", data, size);
#endif
  fdit::fuzz::expectCleanRefusal([&] {
    fdit::trace::TraceReader reader(path);
    fdit::trace::ReplayState state;
    fdit::trace::Record record;
    fdit::trace::RecordKey key;
    while (reader.advance(key)) fdit::trace::decodeChecked(reader, state, record);
  });
  return 0;
}
