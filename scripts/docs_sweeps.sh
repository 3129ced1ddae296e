#!/usr/bin/env bash
# Runs the shipped sweeps (scenarios/sweeps/*.yaml) and copies their plots
# and tables to docs/sweeps/, the images the README shows: for a file with a
# sweep: section, `spatula sweep` and its sweep.png and sweep.md; for one
# without (the grid map), `spatula run` and its map.png and report.md. Then
# it writes the README's sweeps block (where each sweep's flips cross 90 %
# and 50 %) from every sweep under out/sweeps/.
# Usage: scripts/docs_sweeps.sh [NAME...] (default: every file); JOBS=N sets
# --jobs (default: the cores). Runs go to out/sweeps/NAME/.
set -euo pipefail
cd "$(dirname "$0")/.."
spatula=build/release/spatula
jobs="${JOBS:-$(nproc)}"
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in scenarios/sweeps/*.yaml; do names+=("$(basename "$f" .yaml)"); done
fi
mkdir -p docs/sweeps out/sweeps
for name in "${names[@]}"; do
  file="scenarios/sweeps/$name.yaml"
  out="out/sweeps/$name"
  rm -rf "$out"
  start=$(date +%s)
  if grep -q '^sweep:' "$file"; then
    "$spatula" sweep "$file" --out "$out" --jobs "$jobs" --quiet
    cp "$out/sweep.png" "docs/sweeps/$name.png"
    cp "$out/sweep.md" "docs/sweeps/$name.md"
  else
    "$spatula" run "$file" --out "$out" --jobs "$jobs" --quiet > /dev/null
    cp "$out/map.png" "docs/sweeps/$name.png"
    cp "$out/report.md" "docs/sweeps/$name.md"
  fi
  echo "$name: $(( $(date +%s) - start )) s with --jobs $jobs"
done
done_sweeps=()
for f in scenarios/sweeps/*.yaml; do
  name="$(basename "$f" .yaml)"
  [ -f "out/sweeps/$name/sweep.json" ] && done_sweeps+=("out/sweeps/$name")
done
if [ ${#done_sweeps[@]} -gt 0 ]; then
  "$spatula" figures "${done_sweeps[@]}" --readme README.md --block sweeps
fi
