#!/usr/bin/env bash
# slurm_overhead.sh [SCENARIO] [TASKS] [WORK] [ROUNDS]: what Slurm costs a run. Runs
# the scenario (default scenarios/table1.yaml) here with --jobs $(nproc),
# then through a one-node Slurm cluster on this machine (test/slurm/'s
# daemons, started and stopped by their pids) as TASKS (default 4) array
# tasks of one CPU each plus the merge, and prints both wall times, their
# ratio, and whether the merged trials equal the local ones; ROUNDS
# (default 3) alternating pairs, and the median ratio. A figure, not a
# test: run it as root on an idle machine after `make build`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scenario=$(realpath "${1:-$root/scenarios/table1.yaml}")
tasks=${2:-4}
rounds=${4:-3}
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

now_ms() { echo $(( $(date +%s%N) / 1000000 )); }

# One local run into $1; prints its wall time, ms.
local_run() {
  local t0
  t0=$(now_ms)
  (cd "$root" && "$spatula" run "$scenario" --out "$1" --jobs "$(nproc)" --quiet >/dev/null) || true
  echo $(( $(now_ms) - t0 ))
}

# The same through Slurm into $1 (merged: $1/merged); prints its wall time,
# ms, from submission until the queue is empty.
slurm_run() {
  local t0
  t0=$(now_ms)
  (cd "$root" && "$spatula" slurm "$scenario" --out "$1" --tasks "$tasks" --cpus-per-task 1 \
     --partition debug >"$1.submitted")
  while squeue -h -o %i | grep -q .; do
    if [ $(( $(now_ms) - t0 )) -gt $(( kWaitS * 1000 )) ]; then
      echo "slurm_overhead: jobs still queued after ${kWaitS} s" >&2
      exit 1
    fi
    sleep 0.5
  done
  echo $(( $(now_ms) - t0 ))
}

# Rounds alternate the two, so that the machine's drift falls on both.
same_records="$build/test/same_records"
for r in $(seq 1 "$rounds"); do
  local_ms=$(local_run "$work/local-$r")
  slurm_ms=$(slurm_run "$work/slurm-$r")
  if [ -x "$same_records" ]; then
    same=$("$same_records" "$work/local-$r/trials.jsonl" "$work/slurm-$r/merged/trials.jsonl" >"$work/same-$r.txt" 2>&1 &&
           echo "same records" || echo "the records differ: $work/same-$r.txt")
  else
    same="records not checked (build the same_records test tool)"
  fi
  echo "$r $local_ms $slurm_ms $same" >>"$work/rounds.txt"
done

# Each round's walls, and the CPU its trials took (their cpu_time_s summed),
# which says whether a difference is the scheduler's or the trials' own.
python3 - "$work" "$tasks" "$(nproc)" <<'PY'
import json, statistics, sys
work, tasks, cores = sys.argv[1], sys.argv[2], sys.argv[3]
def trial_cpu_s(log):
    return sum(json.loads(l).get("cpu_time_s", 0) for l in open(log) if l.strip())
ratios = []
for line in open(work + "/rounds.txt"):
    r, local_ms, slurm_ms, same = line.split(" ", 3)
    local_s, slurm_s = int(local_ms) / 1000, int(slurm_ms) / 1000
    ratios.append(slurm_s / local_s)
    print("round %s: local --jobs %s %.1f s (trials' CPU %.0f s); Slurm, %s tasks x 1 CPU + merge, %.1f s "
          "(trials' CPU %.0f s): %+.0f %%; %s" % (r, cores, local_s, trial_cpu_s(work + "/local-%s/trials.jsonl" % r),
          tasks, slurm_s, trial_cpu_s(work + "/slurm-%s/merged/trials.jsonl" % r), 100 * (slurm_s / local_s - 1), same.strip()))
print("median Slurm / local wall time over %d rounds: %.2f" % (len(ratios), statistics.median(ratios)))
PY
