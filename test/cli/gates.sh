#!/usr/bin/env bash
# gates.sh SPATULA SCHEMA OUT_DIR: a one-trial run whose expectation cannot
# hold exits 3 and names it on stderr, with its verdict in report.json and a
# JUnit file valid against the schema; --resume of the finished run with an
# expectation that holds (expect: is not in the fingerprint) runs no trial
# and exits 0.
set -u
spatula=$1; schema=$2; out=$3
fail() { echo "gates.sh: $*" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out"
cat > "$out/fails.yaml" <<'YAML'
name: gates_tiny
behavior: flip
trials: 1
seed: 5
locations: [[0.75, 0.00, 0.072]]
realism: ideal
vision: false
expect:
  total:
    scoop: {min_rate: 1, on: lower}   # one trial's interval reaches down to 0.21
YAML
sed 's/scoop: {min_rate: 1, on: lower}.*/scoop: {min_rate: 0}/' "$out/fails.yaml" > "$out/holds.yaml"

"$spatula" run "$out/fails.yaml" --out "$out/run" --jobs 1 --quiet --junit "$out/run.xml" >"$out/stdout" 2>"$out/stderr"
code=$?
cat "$out/stderr"
[ $code -eq 3 ] || fail "an expectation that cannot hold: exit $code, expected 3"
grep -q "^spatula run: expectation failed: total scoop [01]/1 = " "$out/stderr" || fail "no expectation line on stderr"
grep -q "(95 % Wilson)" "$out/stderr" || fail "the failure line lacks its interval"
/usr/bin/python3 - "$out/run/report.json" false <<'PY' || fail "report.json's expectations are not as expected"
import json, sys
e = json.load(open(sys.argv[1]))["expectations"]
assert len(e) == 1 and e[0]["scope"] == "total" and e[0]["stage"] == "scoop" and e[0]["on"] == "lower", e
assert e[0]["n"] == 1 and e[0]["passed"] == (sys.argv[2] == "true"), e
PY
xmllint --noout --schema "$schema" "$out/run.xml" || fail "run.xml does not validate against $schema"
[ "$(grep -c '<testcase ' "$out/run.xml")" -eq 2 ] || fail "run.xml should hold a trial's and an expectation's test case"
grep -q 'classname="gates_tiny.expectations"' "$out/run.xml" || fail "no expectation test case"

before=$(cat "$out/run/trials.jsonl")
"$spatula" run "$out/holds.yaml" --out "$out/run" --jobs 1 --quiet --resume >/dev/null 2>"$out/stderr2"
code=$?
cat "$out/stderr2"
[ $code -eq 0 ] || fail "--resume with an expectation that holds: exit $code, expected 0"
[ "$(cat "$out/run/trials.jsonl")" = "$before" ] || fail "--resume of a finished run ran a trial again"
/usr/bin/python3 - "$out/run/report.json" true <<'PY' || fail "report.json's expectation after --resume"
import json, sys
e = json.load(open(sys.argv[1]))["expectations"]
assert len(e) == 1 and e[0]["passed"] == (sys.argv[2] == "true") and e[0]["min_rate"] == 0, e
PY
echo "gates.sh: ok"
