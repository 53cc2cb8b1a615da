#!/usr/bin/env bash
# slurm_bench_test.sh FDIT SCRATCH
#
# A real single-node Slurm cluster on localhost, started here from a scratch folder of its own
# (a munge key and munged, slurmctld and slurmd on two free ports): a small campaign in the
# repeatable mode (--batches) goes to it as a job array with scripts/slurm/submit.sh --wait,
# the merge job joins the shards, and the merged table must equal a one-process run of the same
# campaign (but for t_init, the one clock in it).
#
# Exit 77 (ctest: skipped) when slurm-wlm or munge is not installed or this is not root (slurmd
# starts jobs as their user); .ci/run installs them and runs as root.
#
# It can never hang a CI job or leave a daemon behind: every daemon runs in the foreground under
# `timeout` (so it dies by itself after $LIFETIME s even if this script is killed with SIGKILL),
# every client call has a time-out of its own, and on any exit the jobs are cancelled and the
# daemons stopped by the pids this script started.
set -euo pipefail
fdit=$(realpath "$1")
scratch_root=$(realpath "$2")
repo=$(cd "$(dirname "$0")/../.." && pwd)
LIFETIME=${SLURM_TEST_LIFETIME:-240}  # seconds any daemon lives at most (ctest's limit: 300)
start=$(date +%s%N)
elapsed() { echo "$((($(date +%s%N) - start) / 1000000)) ms"; }

for tool in munged slurmctld slurmd sbatch sinfo squeue scancel timeout ss; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: $tool not found: the Slurm test needs Debian's slurm-wlm and munge" \
      "(apt-get install -y slurm-wlm munge; .ci/run installs them)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: the Slurm test starts slurmd, which needs root"
  exit 77
fi

mkdir -p "$scratch_root"
s=$(mktemp -d "$scratch_root/slurm.XXXXXX")
# munged wants its socket's folder open to all and short (a socket path has at most 107 bytes).
sock_dir=$(mktemp -d /tmp/fdit-munge.XXXXXX)
chmod 755 "$s" "$sock_dir"
mkdir -p "$s/munge" "$s/state" "$s/spool" "$s/log" "$s/out"
chmod 700 "$s/munge"
daemons=()
stop() {
  local code=$?
  cd /
  if [ -f "$s/slurm.conf" ] && [ ${#daemons[@]} -gt 0 ]; then
    # Jobs first, so no slurmstepd outlives its slurmd; then the daemons, by pid.
    timeout 10 scancel --quiet --user=root 2>/dev/null || true
    for _ in $(seq 20); do
      [ -z "$(timeout 5 squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  for pid in "${daemons[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${daemons[@]}"; do
    for _ in $(seq 20); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
    kill -9 "$pid" 2>/dev/null || true
  done
  rm -rf "$sock_dir"
  if [ "${KEEP_SLURM_SCRATCH:-0}" != 1 ]; then rm -rf "$s"; fi
  exit "$code"
}
trap stop EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
fail() {
  echo "FAIL: $* (after $(elapsed))"
  for f in "$s"/log/*.log "$s"/munge/*.log "$s"/out/*.out; do
    [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }
  done
  exit 1
}
# A daemon in the foreground, bounded in time; its pid (that of `timeout`) is remembered.
daemon() {
  local name=$1
  shift
  timeout -k 5 "$LIFETIME" "$@" >"$s/log/$name.out" 2>&1 &
  daemons+=($!)
}

dd if=/dev/urandom of="$s/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$s/munge/munge.key"
daemon munged munged --foreground --force --key-file="$s/munge/munge.key" \
  --socket="$sock_dir/munge.sock" --pid-file="$s/munge/munged.pid" \
  --log-file="$s/munge/munged.log" --seed-file="$s/munge/munged.seed"
for _ in $(seq 40); do [ -S "$sock_dir/munge.sock" ] && break; sleep 0.25; done
[ -S "$sock_dir/munge.sock" ] || fail "munged did not start"

# Two free neighbouring ports in 20000-59999, none of them a cluster's already.
in_use() { [ -n "$(ss -Hltn "( sport = :$1 or sport = :$(($1 + 1)) )")" ]; }
port=$((20000 + (RANDOM * 32768 + RANDOM) % 20000 * 2))
for _ in $(seq 50); do in_use "$port" || break; port=$((port + 2 > 59998 ? 20000 : port + 2)); done
in_use "$port" && fail "no two free ports found"
cpus=$(nproc)
cat >"$s/slurm.conf" <<EOF
ClusterName=fdittest
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$sock_dir/munge.sock
CredType=cred/munge
StateSaveLocation=$s/state
SlurmdSpoolDir=$s/spool
SlurmctldPidFile=$s/slurmctld.pid
SlurmdPidFile=$s/slurmd.pid
SlurmctldLogFile=$s/log/slurmctld.log
SlurmdLogFile=$s/log/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=fdit Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$s/slurm.conf
daemon slurmctld slurmctld -D -i -f "$SLURM_CONF"
daemon slurmd slurmd -D -N localhost -f "$SLURM_CONF"
state="" up_by=$((SECONDS + 40))
while [ "$SECONDS" -lt "$up_by" ]; do
  state=$(timeout 5 sinfo -h -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fail "the node did not come up idle (sinfo: '${state}')"
echo "cluster up on ports $port and $((port + 1)) after $(elapsed)"

# 2 problems x 2 planners x 3 runs = 12 runs, 3 shards of 4. Two batches take well under the
# scenes' limits, which time_scale widens so that a busy machine cannot cut a run short.
cat >"$s/campaign.yaml" <<EOF
name: slurm
runs: 3
batches: 2
time_scale: 20
problems: [$repo/scenes/dw-r4.yaml, $repo/scenes/rr-r4.yaml]
planners: [eit, fdit]
EOF
cd "$s"
FDIT=$fdit timeout 150 bash "$repo/scripts/slurm/submit.sh" --wait "$s/campaign.yaml" 3 \
  "$s/out" || fail "the array or its merge failed or took longer than 150 s"
echo "array and merge done after $(elapsed)"
[ -f "$s/out/runs.jsonl" ] || fail "the merge wrote no runs.jsonl"
[ "$(wc -l <"$s/out/runs.jsonl")" -eq 12 ] || fail "runs.jsonl does not hold 12 runs"
for i in 1 2 3; do
  [ "$(wc -l <"$s/out/shard-$i-of-3.jsonl")" -eq 4 ] || fail "shard $i does not hold 4 runs"
done
for p in dw-r4 rr-r4; do
  [ -f "$s/out/runs.$p.log" ] || fail "no OMPL log for $p beside the merged runs"
done

timeout 60 "$fdit" bench "$s/campaign.yaml" -j 2 --out "$s/whole.jsonl" >"$s/whole.txt" \
  2>"$s/whole.err" || fail "the one-process run failed"
# Table rows without the t_init column (field 5 when split at '|').
table() { grep '^|' "$1" | awk -F'|' -v OFS='|' '{ $5 = ""; print }'; }
[ "$(table "$s/out/table.md" | wc -l)" -eq 6 ] || fail "the merged table lacks some of its 4 rows"
if ! diff <(table "$s/out/table.md") <(table "$s/whole.txt"); then
  fail "the merged table differs from the one-process table"
fi
table "$s/out/table.md"
echo "PASS: 3 array tasks and a merge on a local Slurm cluster give the one-process table" \
  "($(elapsed))"
