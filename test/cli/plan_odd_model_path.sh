#!/usr/bin/env bash
# plan_odd_model_path.sh SPATULA MODELS_DIR SCRATCH: `spatula plan` with the
# kitchen copied into a folder whose name is not UTF-8 never aborts: it
# writes the plan (exit 0), or says what went wrong (exit 1, "spatula: ...").
set -u
spatula=$1; models=$2; scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
odd="$scratch/$(printf 'models \xff')"
mkdir "$odd" && cp -r "$models"/. "$odd"/ || exit 1
out=$("$spatula" plan --behavior translate --from 0.65,-0.30,0.122 --to 0.80,-0.10,0.122 \
        --model "$odd/kitchen.xml" --out "$scratch/plan.json" 2>&1); code=$?
printf '%s\n' "$out"
case $code in
  0) test -s "$scratch/plan.json" || { echo "exit 0 without plan.json" >&2; exit 1; } ;;
  1) grep -q "^spatula: " <<<"$out" || { echo "exit 1 without a message" >&2; exit 1; } ;;
  *) echo "plan_odd_model_path.sh: exit code $code (an abort is 134)" >&2; exit 1 ;;
esac
