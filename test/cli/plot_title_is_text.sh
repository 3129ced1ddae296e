#!/usr/bin/env bash
# plot_title_is_text.sh SOURCE_DIR SCRATCH: the plot scripts draw a scenario
# name with "$" signs in it (one of them an unbalanced formula to matplotlib's
# mathtext) as plain text, and still write their figures.
set -u
plots=$1/scenarios/plots; scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
python=/usr/bin/python3; [ -x "$python" ] || python=python3
name='grill $\frac$ and $5 or $6'
printf 't_s,segment,site_x,site_y,site_z,site_x_des,site_y_des,site_z_des\n0,go_to,0.6,0,0.3,0.6,0,0.3\n0.5,scoop,0.7,0.1,0.1,0.7,0.1,0.1\n' \
  > records.csv
"$python" "$plots/plot_trial.py" records.csv fig7.png "$name" || { echo "plot_trial.py failed" >&2; exit 1; }
test -s fig7.png || { echo "no fig7.png" >&2; exit 1; }
"$python" -c 'import json, sys; json.dump({"scenario": sys.argv[1], "locations": [{"location": [0.7, 0.0, 0.072], "flip": 1, "trials": 1}], "totals": {"flip": 1, "trials": 1}}, open("report.json", "w"))' "$name"
"$python" "$plots/plot_map.py" report.json map.png || { echo "plot_map.py failed" >&2; exit 1; }
test -s map.png || { echo "no map.png" >&2; exit 1; }
