#!/usr/bin/env bash
# Runs a scenario (default scenarios/table1.yaml, the paper's Table I: 100
# trials, minutes on two cores) with frames and videos of its
# failed trials, opens its report.html in headless Chromium (the same check
# as the test cli.html_report_in_headless_chromium) and saves the screenshot
# the README shows as docs/report.png. Usage: scripts/docs_report.sh
# [SCENARIO]; JOBS=N sets --jobs (default: the cores). The run goes to
# out/docs_report/.
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=${1:-scenarios/table1.yaml}
jobs="${JOBS:-$(nproc)}"
out=out/docs_report
rm -rf "$out"
mkdir -p docs
build/release/spatula run "$scenario" --out "$out" --jobs "$jobs" --quiet --save-frames failed --video failed >/dev/null
/usr/bin/python3 test/cli/html_report_browser.py "$out" docs/report.png
