#!/usr/bin/env bash
# bench-hosts.sh HOSTS CAMPAIGN SHARDS OUT_DIR
#
# Runs a campaign on a list of machines with GNU parallel: SHARDS jobs, job i running
# `fdit bench CAMPAIGN --shard i/SHARDS --resume` on whichever host is free (one job a host at
# a time; a line "2/host" in HOSTS lets it run two), then joins the shards here with
# `fdit bench merge`: OUT_DIR/runs.jsonl, its OMPL logs and OUT_DIR/table.md.
#
# HOSTS is GNU parallel's --sshloginfile: one ssh login a line (host, user@host, "2/host";
# ":" is this machine). Every host must see the same paths as this one (a shared file system,
# or the same checkout and OUT_DIR at the same place): the shards are written there, and run
# again this script resumes each where it stopped. FDIT (default: build/fdit of this checkout)
# names the executable; JOBS (default: the host's core count) the runs a shard makes at once.
# A job log goes to OUT_DIR/parallel.log.
set -euo pipefail
if [ $# -ne 4 ]; then
  echo "usage: $0 HOSTS CAMPAIGN SHARDS OUT_DIR" >&2
  exit 2
fi
hosts=$1 campaign=$(realpath "$2") shards=$3 out=$4
if ! [[ $shards =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: SHARDS must be a whole number of at least 1, not '$shards'" >&2
  exit 2
fi
command -v parallel >/dev/null || { echo "$0: GNU parallel is not installed" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
fdit=$(realpath "${FDIT:-$here/../../build/fdit}")
mkdir -p "$out"
out=$(realpath "$out")
jobs=${JOBS:-'$(nproc)'}  # expanded on the host that runs the shard
# {} is the shard number; parallel quotes nothing in this template, so the paths are quoted.
shard="$(printf '%q' "$fdit") bench $(printf '%q' "$campaign") --shard {}/$shards -j $jobs"
shard+=" --resume --progress lines --out $(printf '%q' "$out")/shard-{}-of-$shards.jsonl"
echo "fdit: $shards shards of $campaign on the hosts of $hosts -> $out"
parallel --will-cite --sshloginfile "$hosts" --jobs 1 --line-buffer --tag \
  --joblog "$out/parallel.log" "$shard" ::: $(seq "$shards") || {
  echo "fdit: some shards did not end well ($out/parallel.log); running this again resumes them" >&2
  exit 1
}
files=()
for ((i = 1; i <= shards; ++i)); do files+=("$out/shard-$i-of-$shards.jsonl"); done
exec "$fdit" bench merge "${files[@]}" --out "$out/runs.jsonl" --table "$out/table.md"
