#!/usr/bin/env bash
# scripts/sanitize.sh [--quick] [ctest options...]: the test suite built with AddressSanitizer
# and UndefinedBehaviorSanitizer (build-fuzz/, scripts/sanitized-build.sh) and run there: a
# leak, an out-of-bounds access or undefined behaviour in the code a test reaches, or in an
# `fdit` process a test starts, fails that test. Options go to ctest, e.g. `-R Hardening`.
# Leaks inside system libraries are suppressed in tests/sanitizer/lsan.supp.
# The whole suite is what CI runs (build-fuzz/ also holds the fuzz targets scripts/fuzz-regress.sh
# replays). --quick: only the suites of the stages that read what a user gives (common, scene,
# trace, bench), of the maths under them (nn, force, validity) and the fuzz replays, for a
# shorter build while working on those stages.
set -euo pipefail
cd "$(dirname "$0")/.."
test_dirs=(build-fuzz)
if [ "${1:-}" = --quick ]; then
  shift
  stages=(common nn force validity scene trace bench)
  bash scripts/sanitized-build.sh fuzzers "${stages[@]/#/fdit_test_}"
  test_dirs=("${stages[@]/#/build-fuzz/tests/}" build-fuzz/fuzz)
else
  bash scripts/sanitized-build.sh
fi
supp="$PWD/tests/sanitizer/lsan.supp"
export ASAN_OPTIONS="detect_leaks=1"
export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Install.* builds an outside program against the installed static libraries, which carry
# the sanitizers' instrumentation here; it is the plain build's test (scripts/test.sh).
# The inspector's window under Xvfb loads the X server's GL driver and unloads it before the
# process ends, so LeakSanitizer sees its allocations in a module it cannot name, and no
# suppression can match them: that one test runs with the leak check off (every other check on).
window='^InspectCli\.TheWindowStartsDrawsAndExitsUnderXvfb$'
for dir in "${test_dirs[@]}"; do
  ctest --test-dir "$dir" -j"${FDIT_JOBS:-2}" --output-on-failure -E "^Install\.|$window" "$@"
done
if [ "${test_dirs[*]}" = build-fuzz ]; then
  ASAN_OPTIONS=detect_leaks=0 ctest --test-dir build-fuzz --output-on-failure -R "$window" "$@"
fi
