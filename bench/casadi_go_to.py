#!/usr/bin/env python3
"""A peer in the bench: spatula's go_to NLP rebuilt in CasADi, and both timed.

`spatula export-go-to` writes one go_to problem (Constraint 10: from home to
the scoop-ready pose of a burger) as JSON: the robot's links, every bound and
node constraint, the cost weights, the guess and the Ipopt options spatula
solves with. This script builds the same NLP the way a CasADi user would (SX
expressions, a textbook recursive Newton-Euler written here, nlpsol with
Ipopt and CasADi's exact Hessian), checks that it is the same problem (its
bounds, and its cost and constraint values at spatula's guess, row by row),
then alternates cold solves: a fresh `spatula export-go-to --solve-only`
process, CasADi on plain SX (CasADi's virtual machine) and CasADi on the same
functions compiled (`jit`, gcc). It prints the medians, the ratios
CasADi / spatula and the iterations, and whether both reach the same optimum.

CasADi comes from PyPI into bench/.venv, made on first use (not needed by the
project's build or tests). Run from anywhere after building spatula:

    python3 bench/casadi_go_to.py [--rounds 5] [--jit-flags=-O1] [--burger X,Y,Z]
"""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

BENCH_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_DIR = os.path.dirname(BENCH_DIR)
VENV_DIR = os.path.join(BENCH_DIR, ".venv")
VENV_PYTHON = os.path.join(VENV_DIR, "bin", "python")

# Same optimum: objective within this relative gap (both stop at Ipopt's tol
# 1e-6 on the scaled KKT error, so the costs agree to a few parts in 1e6 when
# they reach the same local minimum; 1e-4 leaves room and still tells a
# different minimum apart) and the duration T within this many seconds.
COST_RELATIVE_TOLERANCE = 1e-4
DURATION_TOLERANCE_S = 1e-3
# spatula's default solves go_to in the condensed transcription (q = P(t)):
# the same task, its optimum within the Hermite-Simpson error of the paper
# NLP's (cost to 0.2 %, T to 10 ms, as the project's tests hold it).
FORMULATION_COST_TOLERANCE = 2e-3
FORMULATION_DURATION_TOLERANCE_S = 1e-2
# The rebuilt NLP agrees with spatula's at the guess to round-off: the
# constraint rows are torques (N m) and positions (m) of order 1-100.
GUESS_VALUE_TOLERANCE = 1e-8


def ensure_casadi():
    """Re-runs this script in bench/.venv, making it and installing casadi first if needed."""
    if os.path.realpath(sys.prefix) == os.path.realpath(VENV_DIR):
        return
    if not os.path.exists(VENV_PYTHON):
        print(f"making {os.path.relpath(VENV_DIR)} (once) ...", flush=True)
        subprocess.run([sys.executable, "-m", "venv", VENV_DIR], check=True)
    probe = subprocess.run([VENV_PYTHON, "-c", "import casadi"], capture_output=True)
    if probe.returncode != 0:
        print("installing casadi from PyPI into the venv (once) ...", flush=True)
        subprocess.run([VENV_PYTHON, "-m", "pip", "install", "-q", "casadi"], check=True)
    os.execv(VENV_PYTHON, [VENV_PYTHON, os.path.abspath(__file__)] + sys.argv[1:])


def floats(values):
    """JSON numbers, with spatula's "inf" / "-inf" strings for infinite bounds."""
    return [float(v) for v in values]


# ---------------------------------------------------------------------------
# The robot: a textbook Newton-Euler in the world frame, in SX.

def rotation_about(ca, axis, angle):
    """Rodrigues: rotation by `angle` (SX, rad) about the unit `axis` (3 numbers)."""
    x, y, z = axis
    K = ca.DM([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return ca.DM.eye(3) + ca.sin(angle) * K + (1 - ca.cos(angle)) * ca.mtimes(K, K)


def node_function(ca, robot):
    """casadi.Function (q, qd, qdd) -> (u, p_WS, R_WS, v_WS, a_WS) of one node.

    u = D(q) qdd + C(q, qd) qd + G(q) + armature qdd + damping qd (N m); the
    site's position (m), orientation, velocity (m/s) and acceleration without
    gravity (m/s^2), world frame. Links in MuJoCo's conventions (the export's
    robot.links): body frame B at (p_PB, R_PB) in its parent at q = 0, hinge
    about axis_B through p_BJ.
    """
    q = ca.SX.sym("q", 6)
    qd = ca.SX.sym("qd", 6)
    qdd = ca.SX.sym("qdd", 6)
    g_W = ca.DM(robot["gravity_W_m_s2"])
    links = robot["links"]
    # Outward: the base "accelerates" at -g, so that every acceleration below
    # carries gravity (the classic trick); the site's true one adds g back.
    R = ca.DM.eye(3)
    p = ca.DM.zeros(3)
    w = ca.DM.zeros(3)
    wd = ca.DM.zeros(3)
    v = ca.DM.zeros(3)
    a = -g_W
    frames = []
    for i, L in enumerate(links):
        R_PB = ca.DM(L["R_PB"])
        axis = floats(L["axis_B"])
        p_BJ = ca.DM(floats(L["p_BJ_m"]))
        # The hinge anchor is a point of the parent.
        r_PJ = ca.mtimes(R, ca.DM(floats(L["p_PB_m"])) + ca.mtimes(R_PB, p_BJ))
        p_J = p + r_PJ
        v_J = v + ca.cross(w, r_PJ)
        a_J = a + ca.cross(wd, r_PJ) + ca.cross(w, ca.cross(w, r_PJ))
        R0 = ca.mtimes(R, R_PB)
        z = ca.mtimes(R0, ca.DM(axis))
        R_new = ca.mtimes(R0, rotation_about(ca, axis, q[i]))
        w_new = w + z * qd[i]
        wd_new = wd + z * qdd[i] + ca.cross(w, z * qd[i])
        # The body origin is a point of the link, which turns about the anchor.
        r_JB = -ca.mtimes(R_new, p_BJ)
        p, R, w, wd = p_J + r_JB, R_new, w_new, wd_new
        v = v_J + ca.cross(w, r_JB)
        a = a_J + ca.cross(wd, r_JB) + ca.cross(w, ca.cross(w, r_JB))
        frames.append((R, p, z, p_J, w, wd, a))
    # Inward: force and moment about the anchor that each link's parent exerts.
    f_next = ca.DM.zeros(3)
    n_next = ca.DM.zeros(3)
    p_J_next = None
    u = [None] * 6
    for i in reversed(range(6)):
        L = links[i]
        R, p, z, p_J, w, wd, a = frames[i]
        r_BC = ca.mtimes(R, ca.DM(floats(L["p_BCm_m"])))
        a_C = a + ca.cross(wd, r_BC) + ca.cross(w, ca.cross(w, r_BC))
        I_W = ca.mtimes([R, ca.DM(L["I_BCm_B_kgm2"]), R.T])
        F = L["mass_kg"] * a_C
        N = ca.mtimes(I_W, wd) + ca.cross(w, ca.mtimes(I_W, w))
        f = F + f_next
        n = N + ca.cross(p + r_BC - p_J, F) + n_next
        if p_J_next is not None:
            n = n + ca.cross(p_J_next - p_J, f_next)
        u[i] = ca.dot(z, n) + L["armature_kgm2"] * qdd[i] + L["damping_nms"] * qd[i]
        f_next, n_next, p_J_next = f, n, p_J
    # The site rides on link 6.
    R6, p6, _, _, w6, wd6, a6 = frames[-1]
    r_S = ca.mtimes(R6, ca.DM(floats(robot["p_L6S_m"])))
    p_S = p6 + r_S
    R_S = ca.mtimes(R6, ca.DM(robot["R_L6S"]))
    v_S = v + ca.cross(w6, r_S)
    a_S = a6 + ca.cross(wd6, r_S) + ca.cross(w6, ca.cross(w6, r_S)) + g_W
    return ca.Function("node", [q, qd, qdd], [ca.vertcat(*u), p_S, R_S, v_S, a_S],
                       ["q", "qd", "qdd"], ["u", "p_WS", "R_WS", "v_WS", "a_WS"])


# ---------------------------------------------------------------------------
# The NLP, in spatula's variable and row order (so that the two can be
# compared value by value).

def bernstein(n, k, s):
    if k < 0 or k > n:
        return 0.0
    return math.comb(n, k) * s ** k * (1 - s) ** (n - k)


def basis(n, s):
    """Degree-n Bernstein basis at s and its first two derivatives in s."""
    b = [bernstein(n, k, s) for k in range(n + 1)]
    db = [n * (bernstein(n - 1, k - 1, s) - bernstein(n - 1, k, s)) for k in range(n + 1)]
    ddb = [n * (n - 1) * (bernstein(n - 2, k - 2, s) - 2 * bernstein(n - 2, k - 1, s) + bernstein(n - 2, k, s))
           for k in range(n + 1)]
    return b, db, ddb


def constraint_rows(ca, name, site, goal, half_length_m, half_width_m):
    """The node constraint called `name` at one node, from the site's motion."""
    p, R, v, a = site
    if name.startswith("end orientation"):
        E = ca.mtimes(ca.DM(goal["R_WS"]).T, R)  # R_target^T R_WS, identity at the target
        return [0.5 * (E[2, 1] - E[1, 2]), 0.5 * (E[0, 2] - E[2, 0]), 0.5 * (E[1, 0] - E[0, 1])]
    if "speed and acceleration" in name:
        return [ca.dot(v, v), ca.dot(a, a)]
    if name.startswith("blade") and ("above" in name or "clear" in name):
        # The blade's four corners, mid-thickness: their height.
        return [p[2] + R[2, 0] * sx * half_length_m + R[2, 1] * sy * half_width_m
                for sx, sy in ((1, 1), (1, -1), (-1, 1), (-1, -1))]
    if name.startswith("end position") or "workspace" in name or "corridor" in name:
        return [p[0], p[1], p[2]]
    sys.exit(f"casadi_go_to.py: the export has a node constraint '{name}' this script does not know; "
             "add its rows to constraint_rows()")


def build_nlp(ca, problem):
    """x, f, g of the go_to NLP as SX, in spatula's order (segment_nlp.h)."""
    robot, nlp = problem["robot"], problem["nlp"]
    n_nodes = nlp["num_nodes"]
    N = n_nodes - 1
    degree = nlp["bezier_degree"]
    eps = nlp["epsilon_1_s"]
    x = ca.SX.sym("x", nlp["num_vars"])
    q = [x[24 * i: 24 * i + 6] for i in range(n_nodes)]
    qd = [x[24 * i + 6: 24 * i + 12] for i in range(n_nodes)]
    qdd = [x[24 * i + 12: 24 * i + 18] for i in range(n_nodes)]
    u = [x[24 * i + 18: 24 * i + 24] for i in range(n_nodes)]
    a0 = 24 * n_nodes
    alpha = [[x[a0 + 6 * k + j] for j in range(6)] for k in range(degree + 1)]
    T = x[nlp["num_vars"] - 1]

    # One RNEA per node, inlined into the SX graph.
    node = node_function(ca, robot)
    sites = [node(q[i], qd[i], qdd[i]) for i in range(n_nodes)]

    rows = []
    # Constraint 2: inverse dynamics equals the node's torques.
    for i in range(n_nodes):
        rows.append(sites[i][0] - u[i])
    # Constraint 3, Hermite-Simpson (eqs. 8-9) over each interval [2k, 2k+2].
    h = 2 * T / N
    state = [ca.vertcat(q[i], qd[i]) for i in range(n_nodes)]
    rate = [ca.vertcat(qd[i], qdd[i]) for i in range(n_nodes)]
    for k in range(N // 2):
        ia, im, ib = 2 * k, 2 * k + 1, 2 * k + 2
        rows.append(state[im] - 0.5 * (state[ia] + state[ib]) - h * (rate[ia] - rate[ib]) / 8)
        rows.append(state[ib] - state[ia] - h / 6 * (rate[ia] + 4 * rate[im] + rate[ib]))
    # Constraint 7 (eq. 18): y = q - P(t) decays, P the Bezier output.
    for i in range(n_nodes):
        b, db, ddb = basis(degree, i / N)
        for j in range(6):
            P = sum(alpha[k][j] * b[k] for k in range(degree + 1))
            dP = sum(alpha[k][j] * db[k] for k in range(degree + 1))
            ddP = sum(alpha[k][j] * ddb[k] for k in range(degree + 1))
            rows.append(qdd[i][j] - ddP / T ** 2 + 2 * eps * (qd[i][j] - dP / T) + eps ** 2 * (q[i][j] - P))
    # y(0) = 0 and T ydot(0) = 0.
    for j in range(6):
        rows.append(alpha[0][j] - q[0][j])
    for j in range(6):
        rows.append(degree * (alpha[1][j] - alpha[0][j]) - T * qd[0][j])
    # The behaviour's node constraints, each at its nodes, in the export's order.
    half_length_m, half_width_m = 0.5 * nlp["blade_length_m"], 0.5 * nlp["blade_width_m"]
    for c in nlp["node_constraints"]:
        for i in c["nodes"]:
            site = sites[i][1:]
            r = constraint_rows(ca, c["name"], site, nlp["goal"], half_length_m, half_width_m)
            if len(r) != len(c["lower"]):
                sys.exit(f"casadi_go_to.py: '{c['name']}' has {len(c['lower'])} rows in the export, {len(r)} here")
            rows.extend(r)
    g = ca.vertcat(*rows)
    # The natural cost (planner/world.h): sum u^2 + velocity_weight sum |qd|^2 + time_weight T.
    f = (nlp["torque_weight"] * sum(ca.sumsqr(ui) for ui in u)
         + nlp["velocity_weight"] * sum(ca.sumsqr(v) for v in qd) + nlp["time_weight"] * T)
    return x, f, g


def bounds_from_spec(nlp):
    """lbx, ubx, lbg, ubg from the spec's limits and the node constraints' bounds."""
    n_nodes = nlp["num_nodes"]
    ql, qu = floats(nlp["q_lower_rad"]), floats(nlp["q_upper_rad"])
    qd_max, qdd_max, u_max = floats(nlp["qd_limit_rad_s"]), floats(nlp["qdd_limit_rad_s2"]), floats(nlp["u_limit_nm"])
    lbx, ubx = [], []
    for i in range(n_nodes):
        lo = ql + [-v for v in qd_max] + [-v for v in qdd_max] + [-v for v in u_max]
        hi = qu + qd_max + qdd_max + u_max
        if i == 0:  # Constraint 16: the start state is given
            lo[0:12] = hi[0:12] = floats(nlp["q_start_rad"]) + floats(nlp["qd_start_rad_s"])
        if i == n_nodes - 1 and nlp["end_at_rest"]:
            lo[6:12] = hi[6:12] = [0.0] * 6
        if i == n_nodes - 1 and nlp["fix_end_q"]:
            lo[0:6] = hi[0:6] = floats(nlp["q_end_rad"])
        lbx += lo
        ubx += hi
    # Bezier control points within the joint range (convex hull), then T.
    lbx += ql * (nlp["bezier_degree"] + 1) + [nlp["t_min_s"]]
    ubx += qu * (nlp["bezier_degree"] + 1) + [nlp["t_max_s"]]
    equalities = 6 * n_nodes + 24 * ((n_nodes - 1) // 2) + 6 * n_nodes + 12
    lbg, ubg = [0.0] * equalities, [0.0] * equalities
    for c in nlp["node_constraints"]:
        for _ in c["nodes"]:
            lbg += floats(c["lower"])
            ubg += floats(c["upper"])
    return lbx, ubx, lbg, ubg


def check_same_nlp(ca, problem, x, f, g):
    """Exits unless bounds and the values at the guess are spatula's."""
    nlp = problem["nlp"]
    mine = list(bounds_from_spec(nlp))
    theirs = [floats(nlp[k]) for k in ("x_lower", "x_upper", "g_lower", "g_upper")]
    if mine != theirs:
        sys.exit("casadi_go_to.py: the bounds built from the spec are not the transcription's")
    if g.numel() != nlp["num_constraints"] or x.numel() != nlp["num_vars"]:
        sys.exit(f"casadi_go_to.py: built {x.numel()} variables and {g.numel()} rows; "
                 f"spatula has {nlp['num_vars']} and {nlp['num_constraints']}")
    x0 = floats(nlp["guess"]["x"])
    fg = ca.Function("fg", [x], [f, g])
    f0, g0 = fg(x0)
    g_diff = max(abs(a - b) for a, b in zip(g0.full().ravel(), floats(nlp["guess"]["g"])))
    f_diff = abs(float(f0) - nlp["guess"]["cost"])
    print(f"same NLP: {x.numel()} variables, {g.numel()} rows, the same bounds; at spatula's guess the rows differ by at most "
          f"{g_diff:.1e}, the cost by {f_diff:.1e} (of {nlp['guess']['cost']:.6g})")
    if not (g_diff < GUESS_VALUE_TOLERANCE and f_diff < GUESS_VALUE_TOLERANCE * max(1.0, abs(nlp["guess"]["cost"]))):
        sys.exit("casadi_go_to.py: the CasADi NLP is not spatula's (values at the guess differ)")


def ipopt_options(problem):
    """spatula's Ipopt options (planner::BaseIpoptOptions), typed for CasADi."""
    out = {}
    for name, text in problem["ipopt_options"]:
        for kind in (int, float):
            try:
                out[name] = kind(text)
                break
            except ValueError:
                continue
        else:
            out[name] = text
    # spatula stops at this wall time from Ipopt's intermediate callback (3.11
    # has no max_wall_time); CasADi's Ipopt has the option.
    out["max_wall_time"] = float(problem["ipopt_max_wall_time_s"])
    return out


def make_solver(ca, x, f, g, ipopt, jit_flags, scratch):
    opts = {"ipopt": ipopt, "print_time": False}
    if jit_flags is not None:
        # Its files go in `scratch`, which the caller removes.
        opts.update({"jit": True, "compiler": "shell", "jit_cleanup": False,
                     "jit_options": {"flags": jit_flags.split(), "compiler": "gcc", "verbose": False,
                                     "cleanup": False}})
    start = time.perf_counter()
    # The jit writes its C source and objects into the working directory
    # (about 40 MB for this NLP, for the minutes gcc takes): compile in a
    # temporary one, never in the caller's (a source tree, say).
    cwd = os.getcwd()
    os.chdir(scratch)
    try:
        solver = ca.nlpsol("go_to", "ipopt", {"x": x, "f": f, "g": g}, opts)
    finally:
        os.chdir(cwd)
    return solver, time.perf_counter() - start


def casadi_solve(solver, problem):
    nlp = problem["nlp"]
    lbx, ubx, lbg, ubg = bounds_from_spec(nlp)
    # From spatula's guess, no multipliers: the same cold start.
    args = dict(x0=floats(nlp["guess"]["x"]), lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
    start = time.perf_counter()
    sol = solver(**args)
    elapsed = time.perf_counter() - start
    stats = solver.stats()
    x = sol["x"].full().ravel()
    # Time in CasADi's own function evaluations (f, g, their derivatives, the Hessian).
    eval_s = sum(v for k, v in stats.items() if k.startswith("t_wall_nlp_"))
    return {"solve_time_s": elapsed, "iterations": stats["iter_count"], "cost": float(sol["f"]),
            "T_s": float(x[-1]), "status": stats["return_status"], "success": bool(stats["success"]),
            "eval_time_s": eval_s}


def spatula_solve(spatula, model, burger):
    cmd = [spatula, "export-go-to", "--solve-only", "--burger", burger] + (["--model", model] if model else [])
    out = subprocess.run(cmd, capture_output=True, text=True)
    lines = [l for l in out.stdout.splitlines() if l.startswith("{")]
    if not lines:
        sys.exit(f"casadi_go_to.py: {' '.join(cmd)} printed no solve (exit {out.returncode}): {out.stderr.strip()}")
    return json.loads(lines[-1])


def main():
    ensure_casadi()
    import casadi as ca

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spatula", default=os.path.join(REPO_DIR, "build", "release", "spatula"),
                        help="the spatula binary (default: the release build)")
    parser.add_argument("--model", default=None, help="MJCF world (default: spatula's)")
    parser.add_argument("--burger", default="0.64,-0.33,0.073",
                        help="burger bottom centre X,Y,Z, m (default: Table I's first location)")
    parser.add_argument("--rounds", type=int, default=5, help="alternating rounds of solves")
    parser.add_argument("--jit-flags", default="-O1", help="gcc flags of CasADi's jit (e.g. -O3)")
    parser.add_argument("--no-jit", action="store_true", help="plain SX only")
    parser.add_argument("--json", default=None, help="also write the figures here")
    args = parser.parse_args()
    if args.rounds < 1:
        sys.exit("casadi_go_to.py: --rounds must be >= 1")

    with tempfile.TemporaryDirectory() as scratch:
        path = os.path.join(scratch, "go_to_nlp.json")
        cmd = [args.spatula, "export-go-to", "--out", path, "--burger", args.burger]
        if args.model:
            cmd += ["--model", args.model]
        out = subprocess.run(cmd, capture_output=True, text=True)
        if out.returncode != 0 or not os.path.exists(path):
            sys.exit(f"casadi_go_to.py: {' '.join(cmd)} failed (exit {out.returncode}): {out.stderr.strip()}")
        with open(path) as f:
            problem = json.load(f)
    print(f"casadi {ca.__version__}; go_to to the scoop-ready pose of a burger at ({args.burger}) m")

    start = time.perf_counter()
    x, f, g = build_nlp(ca, problem)
    build_s = time.perf_counter() - start
    check_same_nlp(ca, problem, x, f, g)
    ipopt = ipopt_options(problem)
    variants = {"CasADi SX": None}
    if not args.no_jit:
        variants[f"CasADi jit {args.jit_flags}"] = args.jit_flags
    solvers, setup_s = {}, {}
    # The jit's files, kept while its solver lives; removed at exit.
    jit_dir = tempfile.TemporaryDirectory(prefix="spatula-casadi-jit-")
    for name, flags in variants.items():
        solvers[name], setup_s[name] = make_solver(ca, x, f, g, ipopt, flags, jit_dir.name)
    print(f"setup, not in the solve times: SX expressions {build_s:.2f} s; "
          + "; ".join(f"nlpsol {name} {s:.2f} s" for name, s in setup_s.items()))

    # Alternate, so that whatever else runs on the machine weighs on all alike.
    runs = {"spatula": []}
    runs.update({name: [] for name in solvers})
    for r in range(args.rounds):
        runs["spatula"].append(spatula_solve(args.spatula, args.model, args.burger))
        for name, solver in solvers.items():
            runs[name].append(casadi_solve(solver, problem))
        print(f"  round {r + 1}: " + "  ".join(f"{name} {rs[-1]['solve_time_s']:.3f} s" for name, rs in runs.items()),
              flush=True)

    ref = statistics.median(s["solve_time_s"] for s in runs["spatula"])
    # CasADi solves the paper's NLP: its optimum is the paper transcription's
    # (spatula_paper_solve). spatula's timed solve is its default, which may be
    # another transcription of the same task (condensed: q = P(t)), whose
    # optimum differs from the paper NLP's by the Hermite-Simpson error.
    paper_run = problem["spatula_paper_solve"]
    transcription = runs["spatula"][0].get("transcription", "paper")
    print(f"\n  spatula's timed solve: the {transcription} transcription; same optimum: against the paper NLP's "
          f"optimum (cost {paper_run['cost']:.6f}, T {paper_run['T_s']:.4f} s)")
    print(f"\n  {'solver':<22} {'median s':>9} {'min s':>8} {'ratio':>6} {'iters':>6} {'cost':>14} {'T s':>7}  same optimum")
    summary = {}
    for name, rs in runs.items():
        med = statistics.median(s["solve_time_s"] for s in rs)
        best = min(s["solve_time_s"] for s in rs)
        last = rs[-1]
        other_formulation = name == "spatula" and transcription != "paper"
        cost_tol = FORMULATION_COST_TOLERANCE if other_formulation else COST_RELATIVE_TOLERANCE
        t_tol = FORMULATION_DURATION_TOLERANCE_S if other_formulation else DURATION_TOLERANCE_S
        same = (abs(last["cost"] - paper_run["cost"]) <= cost_tol * abs(paper_run["cost"])
                and abs(last["T_s"] - paper_run["T_s"]) <= t_tol)
        ok = all(s["success"] for s in rs)
        iters = sorted({s["iterations"] for s in rs})
        print(f"  {name:<22} {med:9.3f} {best:8.3f} {med / ref:6.2f} {'/'.join(map(str, iters)):>6} "
              f"{last['cost']:14.6f} {last['T_s']:7.4f}  {'yes' if same else 'NO'}{'' if ok else ' (a solve failed)'}")
        summary[name] = {"median_solve_time_s": med, "min_solve_time_s": best, "ratio_to_spatula": med / ref,
                         "iterations": iters, "cost": last["cost"], "T_s": last["T_s"], "same_optimum": same,
                         "all_succeeded": ok, "runs": rs}
        if "eval_time_s" in last:
            summary[name]["median_eval_time_s"] = statistics.median(s["eval_time_s"] for s in rs)
    for name in solvers:
        print(f"  {name}: {summary[name]['median_eval_time_s']:.3f} s of the median solve in CasADi's function "
              "evaluations, the rest in Ipopt")
    if args.json:
        with open(args.json, "w") as out_file:
            json.dump({"casadi_version": ca.__version__, "burger": args.burger, "rounds": args.rounds,
                       "spatula_transcription": transcription, "paper_optimum": paper_run,
                       "setup_s": setup_s, "solvers": summary}, out_file, indent=1)
            out_file.write("\n")


if __name__ == "__main__":
    main()
