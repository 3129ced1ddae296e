#!/usr/bin/env bash
# replay.sh SPATULA SCENARIO OUT_DIR: a run with --save-frames failed and
# --video failed keeps frames and videos for its failed trials only (each
# replayed, and its replay matching its record); `spatula replay` reruns a
# trial and finds it matches its record (exit 0), finds a tampered record
# (exit 3, naming the field), and refuses a trial or folder that is not
# there (exit 2).
set -u
spatula=$1; scenario=$2; out=$3
py=/usr/bin/python3
fail() { echo "replay.sh: $*" >&2; exit 1; }
rm -rf "$out" "$out.tampered"
"$spatula" run "$scenario" --out "$out" --jobs 2 --save-frames failed --video failed --quiet >/dev/null ||
  fail "run: exit $?"
for f in run.json report.html trials.jsonl; do test -s "$out/$f" || fail "no $f"; done
# Frames and videos for exactly the failed trials.
$py - "$out" <<'PY' || exit 1
import json, os, sys
out = sys.argv[1]
recs = [json.loads(l) for l in open(os.path.join(out, "trials.jsonl")) if l.strip()]
failed = [r["trial"] for r in recs if r.get("status") != "ok" or r.get("failed_stage") is not None]
if not failed:
    sys.exit("replay.sh: no trial failed; the scenario must provoke one")
for r in recs:
    t = r["trial"]
    frames = os.path.join(out, "frames", "trial_%04d" % t)
    video = os.path.join(out, "videos", "trial_%04d.mp4" % t)
    has_frames = os.path.isdir(frames) and any(f.endswith(".png") for f in os.listdir(frames))
    has_video = os.path.isfile(video) and os.path.getsize(video) > 0
    if (t in failed) != has_frames or (t in failed) != has_video:
        sys.exit("replay.sh: trial %d (failed: %s) has frames %s, video %s" % (t, t in failed, has_frames, has_video))
    if "video" in r or "plots" in r:
        sys.exit("replay.sh: trial %d's logged record is not the run's (it names frames or a video)" % t)
info = json.load(open(os.path.join(out, "run.json")))
if not info["build"]["executable_digest"]:
    sys.exit("replay.sh: run.json names no executable digest")
replays = {e["trial"]: e["matches"] for e in info.get("replays", [])}
if sorted(replays) != sorted(failed) or not all(replays.values()):
    sys.exit("replay.sh: the failed trials' replays %s, expected %s all matching" % (replays, failed))
print("replay.sh: %d of %d trials failed, each with frames and a video" % (len(failed), len(recs)))
PY
# A trial replayed matches its record.
msg=$("$spatula" replay "$out" --trial 0 2>/dev/null); code=$?
[ $code -eq 0 ] || fail "replay --trial 0: exit $code: $msg"
[ "$msg" = "replay: trial 0 matches its record" ] || fail "replay --trial 0 said: $msg"
# A record edited in a copy of the folder is found out.
cp -r "$out" "$out.tampered"
$py - "$out.tampered/trials.jsonl" <<'PY'
import json, sys
path = sys.argv[1]
recs = [json.loads(l) for l in open(path) if l.strip()]
for r in recs:
    if r["trial"] == 0:
        r["perturbation"]["blade_friction"] += 1e-9
open(path, "w").write("".join(json.dumps(r) + "\n" for r in recs))
PY
msg=$("$spatula" replay "$out.tampered" --trial 0 2>/dev/null); code=$?
[ $code -eq 3 ] || fail "replay of a tampered record: exit $code, expected 3: $msg"
echo "$msg" | grep -q "/perturbation/blade_friction: stored" || fail "the tampered field is not named: $msg"
rm -rf "$out.tampered"
# No such trial, no such folder.
"$spatula" replay "$out" --trial 99 >/dev/null 2>&1; code=$?
[ $code -eq 2 ] || fail "replay --trial 99: exit $code, expected 2"
"$spatula" replay "$out/no_such_run" --trial 0 >/dev/null 2>&1; code=$?
[ $code -eq 2 ] || fail "replay of a missing folder: exit $code, expected 2"
echo "replay.sh: ok"
