#!/usr/bin/env bash
# scripts/sanitize.sh [ctest options...]: the test suite built with AddressSanitizer and
# UndefinedBehaviorSanitizer (build-fuzz/, scripts/sanitized-build.sh) and run there: a leak,
# an out-of-bounds access or undefined behaviour in the code a test reaches, or in an `fdit`
# process a test starts, fails that test. Options go to ctest, e.g. `-R Hardening`. Leaks
# inside system libraries are suppressed in tests/sanitizer/lsan.supp.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/sanitized-build.sh
supp="$PWD/tests/sanitizer/lsan.supp"
export ASAN_OPTIONS="detect_leaks=1"
export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Install.* builds an outside program against the installed static libraries, which carry
# the sanitizers' instrumentation here; it is the plain build's test (scripts/test.sh).
ctest --test-dir build-fuzz -j"${FDIT_JOBS:-2}" --output-on-failure -E '^Install\.' "$@"
