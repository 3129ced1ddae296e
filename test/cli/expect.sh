#!/usr/bin/env bash
# expect.sh CODE SUBSTRING COMMAND...: runs COMMAND, passes if it exits with
# CODE and its output (stdout and stderr) contains SUBSTRING.
set -u
want_code=$1; want_text=$2; shift 2
out=$("$@" 2>&1); code=$?
printf '%s\n' "$out"
if [ "$code" -ne "$want_code" ]; then
  echo "expect.sh: exit code $code, expected $want_code" >&2; exit 1
fi
if ! grep -qF -- "$want_text" <<<"$out"; then
  echo "expect.sh: output lacks '$want_text'" >&2; exit 1
fi
