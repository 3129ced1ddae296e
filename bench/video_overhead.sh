#!/usr/bin/env bash
# video_overhead.sh [SCENARIO] [OUT]: what filming costs a trial. Runs the
# scenario (default scenarios/smoke.yaml) twice, one trial at a time, without
# and with --video, and prints the median of the trials' wall_time_s each
# way and their ratio. A figure, not a test: run it on an idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=${1:-scenarios/smoke.yaml}
out=${2:-out/video_overhead}
spatula=build/release/spatula
rm -rf "$out"
"$spatula" run "$scenario" --out "$out/plain" --jobs 1 --quiet >/dev/null
"$spatula" run "$scenario" --out "$out/video" --jobs 1 --quiet --video >/dev/null
/usr/bin/python3 - "$out" <<'PY'
import json, statistics, sys
def median(d):
    return statistics.median(json.loads(l)["wall_time_s"] for l in open(d + "/trials.jsonl") if l.strip())
plain, video = median(sys.argv[1] + "/plain"), median(sys.argv[1] + "/video")
print("median trial wall time: %.2f s without video, %.2f s with (+%.0f %%)" % (plain, video, 100 * (video / plain - 1)))
PY
