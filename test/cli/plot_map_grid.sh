#!/usr/bin/env bash
# plot_map_grid.sh SOURCE_DIR SCRATCH: plot_map.py draws a synthetic 10 x 8
# grid report (with the kitchen object) and a scattered one, and writes both
# maps.
set -u
plots=$1/scenarios/plots; scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
python=/usr/bin/python3; [ -x "$python" ] || python=python3
"$python" - <<'PY' || { echo "cannot write the reports" >&2; exit 1; }
import json, random
kitchen = {"grill": {"x_m": [0.45, 1.05], "y_m": [-0.65, 0.35], "top_z_m": 0.072},
           "reach": {"x_m": [0.55, 0.95], "y_m": [-0.55, 0.25]}, "robot_base_m": [0, 0, 0],
           "camera": {"position_m": [0.75, -0.15, 1.3],
                      "footprint_m": [[1.26, 0.53], [1.26, -0.83], [0.24, -0.83], [0.24, 0.53]]}}
rows = []
for j in range(8):
    for i in range(10):
        k = (i + j) % 4
        rows.append({"location": [0.58 + i * 0.34 / 9, -0.52 + j * 0.74 / 7, 0.072], "trials": 3, "flip": k % 4 if k < 4 else 3,
                     "failures": {} if k == 3 else {"flip": 3 - k}})
for r in rows:
    r["flip"] = min(r["flip"], 3)
json.dump({"scenario": "grid", "kitchen": kitchen, "locations": rows,
           "totals": {"flip": sum(r["flip"] for r in rows), "trials": 3 * len(rows)}}, open("grid.json", "w"))
rnd = random.Random(1)
rows = [{"location": [rnd.uniform(0.55, 0.95), rnd.uniform(-0.55, 0.25), 0.072], "trials": 2, "flip": rnd.randint(0, 2),
         "failures": {"scoop": 1}} for _ in range(30)]
json.dump({"scenario": "random", "kitchen": kitchen, "locations": rows, "totals": {"flip": 1, "trials": 60}},
          open("random.json", "w"))
PY
for r in grid random; do
  "$python" "$plots/plot_map.py" $r.json $r.png || { echo "plot_map.py failed on $r.json" >&2; exit 1; }
  test -s $r.png || { echo "no $r.png" >&2; exit 1; }
done
