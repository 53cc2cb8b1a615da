#!/usr/bin/env bash
# The README's second command: install (with what only the tests use), build (the web
# inspector too, whose test opens it in Chromium), run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh --tests
bash scripts/build.sh
bash scripts/web.sh
ctest --test-dir build -j"${FDIT_JOBS:-2}" --output-on-failure
