#!/usr/bin/env bash
# compare_real.sh SPATULA LIBRARY OUT_DIR: three of Table I's locations, ten
# trials each, run as the scenario is and with the robot told a blade
# friction of 0.5 (the top of the drawn range, so that it plans for a grip
# the greasier blades lack). The two runs draw the same worlds trial by
# trial, so compare pairs them; it must flag the flip regression (exit 3),
# and find no change between a run and itself (exit 0). LIBRARY: the plan
# library to warm-start from, if it exists (else the trials plan cold).
set -u
spatula=$1; library=$2; out=$3
fail() { echo "compare_real.sh: $*" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out"
lib=(--no-library)
[ -f "$library" ] && lib=(--library "$library")
cat > "$out/default.yaml" <<'YAML'
name: table1_three
behavior: flip
trials: 10
seed: 1
locations:
  - [0.64, -0.33, 0.073]
  - [0.73, -0.18, 0.072]
  - [0.84,  0.12, 0.072]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
vision: true
realism: paper
YAML
{ cat "$out/default.yaml"; printf 'belief:\n  blade_friction: 0.5\n'; } > "$out/told_05.yaml"
for run in default told_05; do
  "$spatula" run "$out/$run.yaml" --out "$out/$run" --jobs 2 --quiet "${lib[@]}" >/dev/null \
    || fail "spatula run $run.yaml: exit $?"
done
"$spatula" compare "$out/default" "$out/told_05" --json "$out/compare.json" > "$out/compare.md"
code=$?
cat "$out/compare.md"
[ $code -eq 3 ] || fail "told 0.5 against the default: exit $code, expected 3 (a significant regression)"
grep -q '"paired": true' "$out/compare.json" || fail "the two runs did not pair"
/usr/bin/python3 - "$out/compare.json" <<'PY' || fail "the regression is not in the flip stage"
import json, sys
c = json.load(open(sys.argv[1]))
flip = [r for r in c["totals"] if r["stage"] == "flip"][0]
assert flip["verdict"] == "regression" and flip["only_a"] > flip["only_b"], flip
PY
"$spatula" compare "$out/default" "$out/default" > "$out/self.md"
code=$?
[ $code -eq 0 ] || fail "a run against itself: exit $code, expected 0"
grep -q "Result: no significant regression" "$out/self.md" || fail "a run against itself reports a change"
echo "compare_real.sh: ok"
