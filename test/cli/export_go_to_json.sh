#!/usr/bin/env bash
# export_go_to_json.sh SPATULA SCRATCH: `spatula export-go-to` writes valid
# JSON with every field bench/casadi_go_to.py reads, sized as the NLP says
# (variables and rows), and --solve-only prints one JSON line with the solve.
set -u
spatula=$1; scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
"$spatula" export-go-to --out "$scratch/go_to_nlp.json" || { echo "export-go-to failed" >&2; exit 1; }
python3 - "$scratch/go_to_nlp.json" <<'PY' || exit 1
import json, sys
d = json.load(open(sys.argv[1]))
robot, nlp = d["robot"], d["nlp"]
assert len(robot["links"]) == 6, len(robot["links"])
for link in robot["links"]:
    for key in ("p_PB_m", "axis_B", "p_BJ_m", "p_BCm_m"):
        assert len(link[key]) == 3, (key, link[key])
    for key in ("R_PB", "I_BCm_B_kgm2"):
        assert len(link[key]) == 3 and all(len(r) == 3 for r in link[key]), (key, link[key])
    assert link["mass_kg"] > 0 and link["armature_kgm2"] >= 0 and link["damping_nms"] >= 0, link
assert len(robot["gravity_W_m_s2"]) == 3 and len(robot["p_L6S_m"]) == 3 and len(robot["R_L6S"]) == 3
n, m = nlp["num_vars"], nlp["num_constraints"]
assert nlp["num_nodes"] == 21 and nlp["bezier_degree"] == 6, nlp["num_nodes"]
assert n == 24 * nlp["num_nodes"] + 7 * 6 + 1, n
for key in ("x_lower", "x_upper"):
    assert len(nlp[key]) == n, key
for key in ("g_lower", "g_upper"):
    assert len(nlp[key]) == m, key
assert len(nlp["guess"]["x"]) == n and len(nlp["guess"]["g"]) == m and nlp["guess"]["cost"] > 0
# Infinite bounds are the strings "inf" / "-inf", which float() reads.
assert all(float(v) == float(v) for v in nlp["g_upper"] + nlp["x_lower"])
for key in ("epsilon_1_s", "torque_weight", "velocity_weight", "time_weight", "t_min_s", "t_max_s",
            "blade_length_m", "blade_width_m", "grill_height_m"):
    assert isinstance(nlp[key], (int, float)), key
assert len(nlp["goal"]["p_WS_m"]) == 3 and len(nlp["goal"]["R_WS"]) == 3
names = [c["name"] for c in nlp["node_constraints"]]
assert any(s.startswith("end position") for s in names) and any(s.startswith("end orientation") for s in names), names
assert any("corridor" in s for s in names) and any("workspace" in s for s in names), names
core = 6 * nlp["num_nodes"] + 24 * (nlp["num_nodes"] - 1) // 2 + 6 * nlp["num_nodes"] + 12
assert core + sum(len(c["nodes"]) * len(c["lower"]) for c in nlp["node_constraints"]) == m, m
options = dict(d["ipopt_options"])
assert options["hessian_approximation"] == "exact" and options["linear_solver"] == "mumps", options
assert float(options["tol"]) > 0 and d["ipopt_max_wall_time_s"] > 0
p = d["spatula_paper_solve"]
assert p["success"] and p["iterations"] > 0 and p["solve_time_s"] > 0 and len(p["x"]) == n, p["status"]
assert nlp["t_min_s"] <= p["T_s"] <= nlp["t_max_s"] and p["cost"] > 0
# The timed solve is the default's (go_to condensed): the same task, its
# optimum within the two transcriptions' difference of the paper NLP's.
s = d["spatula_solve"]
assert s["transcription"] == "condensed", s["transcription"]
assert s["success"] and s["iterations"] > 0 and s["solve_time_s"] > 0, s["status"]
assert abs(s["cost"] - p["cost"]) <= 2e-3 * p["cost"] and abs(s["T_s"] - p["T_s"]) <= 0.01, (s, p["cost"], p["T_s"])
PY
line=$("$spatula" export-go-to --solve-only | tail -n 1) || { echo "--solve-only failed" >&2; exit 1; }
python3 -c 'import json, sys; s = json.loads(sys.argv[1]); assert s["success"] and s["solve_time_s"] > 0 and s["iterations"] > 0 and s["T_s"] > 0 and s["cost"] > 0 and s["transcription"] == "condensed", s' "$line" || exit 1
line=$("$spatula" export-go-to --solve-only --transcription paper | tail -n 1) || { echo "--solve-only --transcription paper failed" >&2; exit 1; }
python3 -c 'import json, sys; s = json.loads(sys.argv[1]); assert s["success"] and s["transcription"] == "paper", s' "$line" || exit 1
test ! -e go_to_nlp.json || { echo "--solve-only wrote a file" >&2; exit 1; }
echo "export-go-to: valid JSON, $(wc -c < "$scratch/go_to_nlp.json") bytes"
