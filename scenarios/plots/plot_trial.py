#!/usr/bin/env python3
"""Fig. 7 of the paper for one trial: the planned (desired) against the
simulated (actual) spatula centre, x, y and z over time, with the
sub-behaviour boundaries marked.

usage: plot_trial.py RECORDS.csv OUT.png [TITLE]
RECORDS.csv is what `spatula trial --records` and `spatula run --save-frames`
write (t_s, segment, site_x..z, site_x_des..z_des, ...).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    path, out = argv[1], argv[2]
    title = argv[3] if len(argv) > 3 else path
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print(f"{path}: no records", file=sys.stderr)
        return 1
    t = [float(r["t_s"]) for r in rows]
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, c in zip(axes, "xyz"):
        ax.plot(t, [float(r[f"site_{c}_des"]) for r in rows], "--", color="tab:blue", label="desired (planned)")
        ax.plot(t, [float(r[f"site_{c}"]) for r in rows], "-", color="tab:orange", lw=1, label="actual (simulated)")
        if "burger_x" in rows[0]:
            ax.plot(t, [float(r[f"burger_{c}"]) for r in rows], ":", color="tab:brown", lw=1, label="burger centre")
        ax.set_ylabel(f"{c} (m)")
        ax.grid(alpha=0.3)
    # Sub-behaviour boundaries.
    start = {}
    for r in rows:
        start.setdefault(r["segment"], float(r["t_s"]))
    for name, t0 in start.items():
        for ax in axes:
            ax.axvline(t0, color="grey", lw=0.6)
        axes[0].annotate(name, (t0, 1.0), xycoords=("data", "axes fraction"), fontsize=8,
                         xytext=(2, -10), textcoords="offset points")
    axes[0].legend(loc="lower right", fontsize=8)
    axes[-1].set_xlabel("time (s)")
    # The title carries the scenario's name as written: "$" is a dollar sign,
    # not the start of a formula (an unbalanced one would fail the figure).
    fig.suptitle(f"Spatula centre, desired vs actual: {title}", fontsize=10, parse_math=False)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
