#!/usr/bin/env bash
# slurm_overhead.sh [SCENARIO] [TASKS] [WORK]: what Slurm costs a run. Runs
# the scenario (default scenarios/table1.yaml) here with --jobs $(nproc),
# then through a one-node Slurm cluster on this machine (test/slurm/'s
# daemons, started and stopped by their pids) as TASKS (default 4) array
# tasks of one CPU each plus the merge, and prints both wall times, their
# ratio, and whether the merged trials equal the local ones. A figure, not
# a test: run it as root on an idle machine after `make build`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scenario=$(realpath "${1:-$root/scenarios/table1.yaml}")
tasks=${2:-4}
work=$(realpath -m "${3:-$root/out/slurm_overhead}")
build="$root/build/release"
readonly kWaitS=3600

export SLURM_TEST_DIR="$work/cluster"
# shellcheck source=../test/slurm/slurm_cluster.sh
. "$root/test/slurm/slurm_cluster.sh"
slurm_cluster_stop
rm -rf "$work"
mkdir -p "$work/cluster"
trap slurm_cluster_stop EXIT
slurm_cluster_install && slurm_cluster_configure && slurm_cluster_start ||
  { echo "slurm_overhead: a one-node Slurm cluster could not start here (reason above)" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >/dev/null
spatula="$work/prefix/bin/spatula"
# The plan library both runs warm-start from, built before either is timed.
(cd "$root" && "$spatula" library build >/dev/null)

start_ms=$(( $(date +%s%N) / 1000000 ))
(cd "$root" && "$spatula" run "$scenario" --out "$work/local" --jobs "$(nproc)" --quiet >/dev/null) || true
local_ms=$(( $(date +%s%N) / 1000000 - start_ms ))

start_ms=$(( $(date +%s%N) / 1000000 ))
(cd "$root" && "$spatula" slurm "$scenario" --out "$work/slurm" --tasks "$tasks" --cpus-per-task 1 \
   --partition debug >"$work/submitted")
while squeue -h -o %i | grep -q .; do
  if [ $(( $(date +%s%N) / 1000000 - start_ms )) -gt $(( kWaitS * 1000 )) ]; then
    echo "slurm_overhead: jobs still queued after ${kWaitS} s" >&2
    exit 1
  fi
  sleep 0.5
done
slurm_ms=$(( $(date +%s%N) / 1000000 - start_ms ))

same_records="$build/test/same_records"
if [ -x "$same_records" ]; then
  same=$("$same_records" "$work/local/trials.jsonl" "$work/slurm/merged/trials.jsonl" >"$work/same.txt" 2>&1 &&
         echo "the merged records equal the local ones" || echo "the records differ: $work/same.txt")
else
  same="not checked: build the same_records test tool"
fi
echo "local --jobs $(nproc): $(( local_ms / 1000 )).$(( local_ms % 1000 / 100 )) s;" \
  "Slurm, $tasks tasks x 1 CPU + merge: $(( slurm_ms / 1000 )).$(( slurm_ms % 1000 / 100 )) s" \
  "($(( (100 * slurm_ms + local_ms / 2) / local_ms - 100 )) % more); $same"
