#!/usr/bin/env bash
# service_rejects.sh SPATULA SCENARIO SUBSTRING OUT_DIR: `spatula service
# SCENARIO --out OUT_DIR` must exit 2 with SUBSTRING in its message and
# leave OUT_DIR uncreated.
set -u
spatula=$1; scenario=$2; want_text=$3; out_dir=$4
rm -rf "$out_dir"
out=$("$spatula" service "$scenario" --out "$out_dir" 2>&1); code=$?
printf '%s\n' "$out"
if [ "$code" -ne 2 ]; then echo "service_rejects.sh: exit code $code, expected 2" >&2; exit 1; fi
if ! grep -qF -- "$want_text" <<<"$out"; then echo "service_rejects.sh: output lacks '$want_text'" >&2; exit 1; fi
if [ -e "$out_dir" ]; then echo "service_rejects.sh: $out_dir was written" >&2; exit 1; fi
