# The README's test command on Debian 12, then scripts/artifacts.sh; out/artifacts/ (the
# gallery, the HTML steppers, inspector screenshots, the trace and a README.html linking them)
# is uploaded for reviewers, also when a test failed.
name: ci
on:
  push:
  pull_request:
jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 60
    steps:
      - name: Git, for the checkout and the trace headers' commit
        run: |
          apt-get update -qq
          DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
            git ca-certificates >/dev/null
      - uses: actions/checkout@v4
      - name: Trust the checkout (the container's root does not own it)
        run: git config --global --add safe.directory "$GITHUB_WORKSPACE"
      - name: Slurm, munge and GNU parallel, so the campaign scripts' tests run (as root)
        run: bash scripts/deps.sh --cluster
      - name: Test (bash scripts/test.sh, as the README says)
        run: bash scripts/test.sh
      - name: Format (clang-format 14 over the tracked sources, scripts/format.sh --check)
        run: bash scripts/format.sh --check
      - name: The core alone (-DFDIT_VIZ=OFF, scripts/core.sh)
        run: bash scripts/core.sh
      - name: Artifacts (out/artifacts, its pages checked in headless Chromium)
        if: success() || failure()
        run: bash scripts/artifacts.sh
      - name: Sanitizers (the whole test suite under ASan + UBSan, build-fuzz/)
        run: bash scripts/sanitize.sh
      - name: Fuzz regression (the committed corpus and past findings, then fixed-seed mutations)
        run: bash scripts/fuzz-regress.sh
      - uses: actions/upload-artifact@v4
        if: success() || failure()
        with:
          name: fdit-artifacts
          path: out/artifacts/
          if-no-files-found: warn
