#!/usr/bin/env bash
# spatula slurm on a real one-node Slurm cluster: the installed spatula
# (cmake --install) submits an 8-trial scenario as an array of 4 shards and
# the merge; one shard's folder is left half done beforehand, as a task
# killed mid-run leaves it, and its task must resume it. The merged
# trials.jsonl must equal a local run's, wall-clock fields aside. Exit 77
# (ctest SKIP) only when the daemons cannot start, with the reason.
#
# usage: slurm_test.sh BUILD_DIR SAME_RECORDS SCENARIO WORK_DIR
set -euo pipefail
build=$1 same_records=$2 scenario=$(realpath "$3") work=$4
here=$(cd "$(dirname "$0")" && pwd)
readonly kSkip=77 kWaitS=240 kShards=4

export SLURM_TEST_DIR="$work/cluster"
# shellcheck source=slurm_cluster.sh
. "$here/slurm_cluster.sh"
# Daemons an earlier run left (killed at ctest's timeout, past its trap), by their pid files.
slurm_cluster_stop
rm -rf "$work"
mkdir -p "$work/cluster"
trap slurm_cluster_stop EXIT

if ! slurm_cluster_install || ! slurm_cluster_configure || ! slurm_cluster_start; then
  echo "slurm test: SKIPPED: a one-node Slurm cluster could not start here (reason above)" >&2
  exit $kSkip
fi

# The installed spatula, as a cluster's nodes would have it.
cmake --install "$build" --prefix "$work/prefix" >/dev/null
spatula="$work/prefix/bin/spatula"
# A path a shell would split or unquote: the scripts must quote it.
out="$work/it's a run"

# Shard 1 half done: its first trial logged and a torn line after it.
"$spatula" run "$scenario" --out "$out/shard-1" --shard 1/$kShards --jobs 1 --quiet >/dev/null
head -n 1 "$out/shard-1/trials.jsonl" >"$work/first"
{ cat "$work/first"; printf '{"trial": 5, "cut sh'; } >"$out/shard-1/trials.jsonl"

"$spatula" slurm "$scenario" --out "$out" --tasks $kShards --cpus-per-task 1 --partition debug --time 10:00 \
  | tee "$work/submitted"
grep -q "merged report: $out/merged/report.md" "$work/submitted"

# Every job of ours gone from the queue, or the time is up.
start=$(date +%s)
while squeue -h -o %i | grep -q .; do
  if [ $(( $(date +%s) - start )) -gt $kWaitS ]; then
    echo "slurm test: jobs still queued after ${kWaitS} s:" >&2
    squeue >&2
    tail -20 "$out"/slurm/*.out >&2 || true
    exit 1
  fi
  sleep 2
done
echo "slurm test: the jobs took $(( $(date +%s) - start )) s"

if [ ! -s "$out/merged/trials.jsonl" ]; then
  echo "slurm test: no merged trials.jsonl; the jobs' output:" >&2
  tail -20 "$out"/slurm/*.out >&2 || true
  tail -20 "$SLURM_TEST_DIR/log/slurmctld.log" >&2
  exit 1
fi
grep -q "resuming: 1 of 2 trials" "$out/slurm/shard-1.out" ||
  { echo "slurm test: shard 1's task did not resume its half-done folder:" >&2; cat "$out/slurm/shard-1.out" >&2; exit 1; }

# The same scenario run here, unsharded.
"$spatula" run "$scenario" --out "$work/local" --jobs 1 --quiet >/dev/null
"$same_records" "$work/local/trials.jsonl" "$out/merged/trials.jsonl"
cmp "$work/local/scenario.json" "$out/merged/scenario.json"
echo "slurm test: the merged run equals the local run"
