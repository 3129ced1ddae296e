#!/usr/bin/env bash
# sweep_resume.sh SPATULA SCENARIO OUT_DIR: a sweep killed (SIGKILL, its
# whole process group) once its first cell's log has a record, then
# `--resume`, must end with every trial of every cell logged exactly once,
# the records written before the kill kept as they were.
set -u
spatula=$1; scenario=$2; out_dir=$3
fail() { echo "sweep_resume.sh: $*" >&2; exit 1; }
rm -rf "$out_dir"
setsid "$spatula" sweep "$scenario" --out "$out_dir" --jobs 1 --quiet >/dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do
  [ -s "$out_dir/cell_00/trials.jsonl" ] && break
  sleep 0.1
done
[ -s "$out_dir/cell_00/trials.jsonl" ] || { kill -9 -- "-$pid"; fail "no record in cell_00 after 60 s"; }
kill -9 -- "-$pid"
wait "$pid" 2>/dev/null
[ -e "$out_dir/sweep.json" ] && fail "the sweep finished before it was killed; nothing was tested"
before=$(head -n 1 "$out_dir/cell_00/trials.jsonl")
"$spatula" sweep "$scenario" --out "$out_dir" --jobs 1 --quiet >/dev/null 2>&1
[ $? -eq 2 ] || fail "a second sweep into the killed one's folder without --resume was not refused with exit 2"
msg=$("$spatula" sweep "$scenario" --out "$out_dir" --resume --jobs 1 --quiet 2>&1 >/dev/null) || fail "--resume: exit $?: $msg"
[ -e "$out_dir/sweep.json" ] || fail "no sweep.json after --resume"
[ "$(head -n 1 "$out_dir/cell_00/trials.jsonl")" = "$before" ] || fail "cell_00's first record changed"
for cell in cell_00 cell_01; do
  trials=$(/usr/bin/python3 -c 'import json,sys; print(sorted(json.loads(l)["trial"] for l in open(sys.argv[1]) if l.strip()))' \
           "$out_dir/$cell/trials.jsonl")
  [ "$trials" = "[0, 1]" ] || fail "$cell logged trials $trials, expected [0, 1]"
done
echo "sweep_resume.sh: ok"
