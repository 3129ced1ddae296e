#!/usr/bin/env bash
# plan_library.sh SPATULA DIR: `spatula library build` writes a small plan
# library (a coarse grid), `library check` finds it current for its options
# and not for others, `plan` starts warm from it (and cold without it), a
# second build leaves a current library alone, and a file that is not a
# library is refused with its path.
set -u
spatula=$1; dir=$2
rm -rf "$dir" && mkdir -p "$dir" || exit 1
lib="$dir/lib.cbor"
fail() { echo "plan_library.sh: $*" >&2; exit 1; }

out=$("$spatula" library build --step 0.3 --out "$lib" 2>&1) || fail "build failed: $out"
printf '%s\n' "$out"
test -s "$lib" || fail "no library written"
grep -q "plans" <<<"$out" || fail "build did not say what it wrote"

"$spatula" library check --library "$lib" || fail "a fresh library is not current"
out=$("$spatula" library check --library "$lib" --cost paper 2>&1); code=$?
printf '%s\n' "$out"
[ "$code" -eq 1 ] || fail "check with another cost exited $code, expected 1"
grep -q "built for other options" <<<"$out" || fail "check did not say why the library is not current"

out=$("$spatula" plan --behavior flip --burger 0.65,-0.18,0.072 --library "$lib" --out "$dir/warm.json" 2>&1) ||
  fail "warm plan failed: $out"
printf '%s\n' "$out"
grep -q "warm starts" <<<"$out" || fail "plan did not use the library"
[ "$(grep -c '(warm)' <<<"$out")" -eq 5 ] || fail "not every segment of the plan started warm"

out=$("$spatula" plan --behavior flip --burger 0.65,-0.18,0.072 --library "$lib" --no-library --out "$dir/cold.json" 2>&1) ||
  fail "cold plan failed: $out"
grep -q "(warm)" <<<"$out" && fail "--no-library still started warm"
out=$("$spatula" plan --behavior flip --burger 0.65,-0.18,0.072 --library "$lib" --cost paper --out "$dir/paper.json" 2>&1) ||
  fail "paper-cost plan failed: $out"
grep -q "not used" <<<"$out" || fail "a library of another cost was not refused"
grep -q "(warm)" <<<"$out" && fail "a library of another cost was used"

before=$(stat -c %Y "$lib")
out=$("$spatula" library build --step 0.3 --out "$lib" 2>&1) || fail "second build failed: $out"
grep -q "is current" <<<"$out" || fail "a current library was rebuilt: $out"
[ "$(stat -c %Y "$lib")" = "$before" ] || fail "a current library was rewritten"

printf 'not a library' > "$dir/bad.cbor"
out=$("$spatula" library check --library "$dir/bad.cbor" 2>&1); code=$?
printf '%s\n' "$out"
[ "$code" -eq 1 ] || fail "check of a bad file exited $code, expected 1"
grep -qF "$dir/bad.cbor" <<<"$out" || fail "the bad file's path is not named"
out=$("$spatula" plan --behavior flip --burger 0.65,-0.18,0.072 --library "$dir/bad.cbor" --out "$dir/bad.json" 2>&1) ||
  fail "a bad library stopped the plan: $out"
grep -q "not used" <<<"$out" || fail "plan did not say the bad library was not used"
out=$("$spatula" bench --quick --baseline none --library "$dir/bad.cbor" --out "$dir/bad_bench.json" 2>&1) ||
  fail "a bad library stopped the bench: $out"
grep -q "not used" <<<"$out" || fail "bench did not say the bad library was not used"
grep -qF "$dir/bad.cbor" <<<"$out" || fail "bench did not name the bad library"
grep -q "warm from the plan library" <<<"$out" && fail "bench planned warm from a bad library"
echo "plan_library.sh: ok"
