#!/usr/bin/env bash
# scripts/fuzz-regress.sh [TARGET...]: CI's fuzz step, a regression run whose result depends on
# the commit alone. For every target (default: all), libFuzzer (build-fuzz/,
# scripts/sanitized-build.sh) first runs each input of the committed corpus (fuzz/corpus/TARGET)
# and every past finding (fuzz/regressions/TARGET) once, then makes FDIT_FUZZ_RUNS executions in
# all (default 20000; index an eighth of it: each of its inputs opens a trace and rebuilds its
# index, 140-250 a second, so a full share would take 2 min on its own) of
# mutations from the fixed seed FDIT_FUZZ_SEED (default 1), starting from
# a scratch copy of the corpus, so the repository's files are never written. Open-ended fuzzing
# is scripts/fuzz.sh.
#
# The same commit gives the same run, input for input: the harnesses' scratch paths have a
# fixed length (fuzz_support.cpp), and address-space randomisation is switched off for the run
# (setarch -R), because the coverage of one input depends on where the heap put its strings
# (libstdc++ compares pointers: std::string's aliasing test) and libFuzzer's comparison
# dictionary picks up pointer values, so with addresses random the mutations part from the run
# before after a few hundred inputs. Where the kernel refuses that (a container whose seccomp
# profile forbids personality(2)), the step replays the corpus and the findings only, which
# repeats whatever the addresses; its lines say so. Each target prints one line (inputs, runs,
# coverage, corpus): two runs of one commit print the same lines. Any finding (crash, leak,
# undefined behaviour, an exception that is not a user's error, 30 s on one input, 2 GB) fails
# the step, its input saved in build-fuzz/crashes/ and its log in build-fuzz/regress/.
set -euo pipefail
cd "$(dirname "$0")/.."
all=(scene robot trace trace_zstd index recipe campaign)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
runs=${FDIT_FUZZ_RUNS:-20000}
seed=${FDIT_FUZZ_SEED:-1}
for t in "${targets[@]}"; do
  case " ${all[*]} " in *" $t "*) ;; *) echo "scripts/fuzz-regress.sh: no target '$t' (${all[*]})" >&2; exit 2 ;; esac
done

bash scripts/sanitized-build.sh "${targets[@]/#/fuzz_}"

if setarch "$(uname -m)" -R true 2>/dev/null; then
  fixed=(setarch "$(uname -m)" -R)
else
  fixed=()
  runs=0
  echo "fuzz regression: setarch -R is refused here, so the corpus and the findings are replayed" \
    "without mutations (mutations from a fixed seed repeat only with addresses fixed)"
fi

mkdir -p build-fuzz/regress build-fuzz/crashes
failed=()
for t in "${targets[@]}"; do
  work=build-fuzz/regress/$t
  rm -rf "$work"
  mkdir -p "$work"
  shared=$t
  [ "$t" = trace_zstd ] && shared=trace  # its harness compresses trace's corpus itself
  cp -r "fuzz/corpus/$shared" "$work/corpus"
  dirs=("$work/corpus")
  findings=0
  if [ -d "fuzz/regressions/$t" ]; then  # there once the target has had a finding
    dirs+=("fuzz/regressions/$t")
    findings=$(find "fuzz/regressions/$t" -type f | wc -l)
  fi
  inputs=$(find "fuzz/corpus/$shared" -type f | wc -l)
  log=build-fuzz/regress/$t.log
  status=0
  t_runs=$runs extra=()
  # index: an eighth of the runs (see above), and no comparison tracing: an index write compares
  # the clock with the trace's time and formats the PID, values that differ every run, and
  # libFuzzer's comparison dictionary would feed them into the mutations.
  [ "$t" = index ] && t_runs=$((runs / 8)) extra=(-use_cmp=0)
  "${fixed[@]}" "build-fuzz/fuzz/fuzz_$t" -seed="$seed" -runs="$t_runs" "${extra[@]}" -reload=0 -timeout=30 \
    -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="build-fuzz/crashes/$t-" "${dirs[@]}" \
    >"$log" 2>&1 || status=$?
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -n 1 || true)
  if [ "$t_runs" -gt 0 ]; then
    summary="seed $seed, $(sed -E 's/^#([0-9]+)[[:space:]]+DONE[[:space:]]+cov: ([0-9]+) ft: ([0-9]+) corp: ([0-9]+).*/\1 runs: cov \2, ft \3, corpus \4/' <<<"$done_line")"
  else
    summary="no mutations"  # replayed only: its coverage counts vary with the addresses
  fi
  if [ "$status" -eq 0 ] && [ -n "$done_line" ]; then
    echo "fuzz $t: $inputs corpus inputs and $findings past findings replayed, $summary; no finding"
  else
    echo "fuzz $t: FAILED (exit $status); see $log and build-fuzz/crashes/"
    grep -E 'ERROR|SUMMARY|fuzz: not a user|Test unit written' "$log" | head -n 5 | sed 's/^/  /'
    failed+=("$t")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz regression: findings in ${failed[*]}" >&2
  exit 1
fi
