#!/usr/bin/env bash
# Runs the shipped sweeps (scenarios/sweeps/*.yaml with a sweep: section)
# and copies each sweep.png to docs/sweeps/NAME.png, the plots the README
# shows. Usage: scripts/docs_sweeps.sh [NAME...] (default: every sweep);
# JOBS=N sets --jobs (default: the cores). Runs go to out/sweeps/NAME/.
set -euo pipefail
cd "$(dirname "$0")/.."
spatula=build/release/spatula
jobs="${JOBS:-$(nproc)}"
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in scenarios/sweeps/*.yaml; do
    grep -q '^sweep:' "$f" && names+=("$(basename "$f" .yaml)")
  done
fi
mkdir -p docs/sweeps out/sweeps
for name in "${names[@]}"; do
  out="out/sweeps/$name"
  rm -rf "$out"
  "$spatula" sweep "scenarios/sweeps/$name.yaml" --out "$out" --jobs "$jobs" --quiet
  cp "$out/sweep.png" "docs/sweeps/$name.png"
  cp "$out/sweep.md" "docs/sweeps/$name.md"
done
