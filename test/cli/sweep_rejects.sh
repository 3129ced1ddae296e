#!/usr/bin/env bash
# sweep_rejects.sh SPATULA OUT_DIR SUBSTRING ARGS...: `spatula sweep ARGS
# --out OUT_DIR` must exit 2 with SUBSTRING in its message and leave
# OUT_DIR uncreated.
set -u
spatula=$1; out_dir=$2; want_text=$3; shift 3
rm -rf "$out_dir"
out=$("$spatula" sweep "$@" --out "$out_dir" 2>&1); code=$?
printf '%s\n' "$out"
if [ "$code" -ne 2 ]; then echo "sweep_rejects.sh: exit code $code, expected 2" >&2; exit 1; fi
if ! grep -qF -- "$want_text" <<<"$out"; then echo "sweep_rejects.sh: output lacks '$want_text'" >&2; exit 1; fi
if [ -e "$out_dir" ]; then echo "sweep_rejects.sh: $out_dir was written" >&2; exit 1; fi
