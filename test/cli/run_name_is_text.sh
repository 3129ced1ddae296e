#!/usr/bin/env bash
# run_name_is_text.sh SPATULA SCRATCH NAME [FILE_NAME]: one trial of a scenario
# named NAME (smoke.yaml's first location, every perturbation), run with
# --save-frames from SCRATCH as the working folder. The name reaches the plot
# scripts as text, never through a shell: no file "pwned" appears anywhere,
# fig7.png (whose title carries the name) and map.png are written, and the
# reports hold the name as written. FILE_NAME (default scenario.yaml, printf
# escapes such as \xff allowed) names the scenario file: it may hold bytes
# that are not UTF-8.
set -u
spatula=$1; scratch=$2; name=$3; file=$(printf '%b' "${4:-scenario.yaml}")
started_in=$PWD
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
# The name as a double-quoted YAML string.
quoted=$(python3 -c 'import json, sys; print(json.dumps(sys.argv[1]))' "$name")
cat > "$file" <<YAML
name: $quoted
behavior: flip
trials: 1
seed: 7
locations:
  - [0.73, -0.18, 0.072]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
vision: true
YAML
"$spatula" run "$file" --out out --jobs 1 --save-frames --quiet; code=$?
fail() { echo "run_name_is_text.sh: $*" >&2; exit 1; }
[ "$code" -eq 0 ] || fail "spatula run exited $code"
found=$(find "$scratch" -name pwned; find "$started_in" -maxdepth 1 -name pwned)
[ -z "$found" ] || fail "the name reached a shell: $found exists"
[ -s out/frames/trial_0000/fig7.png ] || fail "no out/frames/trial_0000/fig7.png: $(grep -o '"frames_error":"[^"]*"' out/trials.jsonl)"
[ -s out/map.png ] || fail "no out/map.png"
python3 - "$name" <<'PY' || fail "the reports do not hold the name as written"
import json, sys
name = sys.argv[1]
assert json.load(open("out/report.json"))["scenario"] == name
meta = json.load(open("out/scenario.json"))
assert meta["scenario"] == name and json.dumps(name)[1:-1] in meta["text"], meta
rec = json.loads(open("out/trials.jsonl").readline())
assert "frames_error" not in rec, rec["frames_error"]
PY
