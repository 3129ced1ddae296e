#!/usr/bin/env python3
"""A map of the grill (top view, robot base frame) with each scenario
location coloured by its flip success ratio and labelled k/n.

usage: plot_map.py REPORT.json OUT.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[1]) as f:
        report = json.load(f)
    fig, ax = plt.subplots(figsize=(7, 7))
    grill = report.get("grill")
    if grill:
        (x0, x1), (y0, y1) = grill["x_m"], grill["y_m"]
        ax.add_patch(patches.Rectangle((y0, x0), y1 - y0, x1 - x0, facecolor="0.85", edgecolor="0.3"))
        ax.set_xlim(y1 + 0.05, y0 - 0.05)  # +y to the left: the view from behind the robot, x up
        ax.set_ylim(x0 - 0.05, x1 + 0.05)
    cmap = plt.get_cmap("RdYlGn")
    locations = report.get("locations", [])
    # Rows at the same x-y (Table I lists (0.64, -0.33) at two grill heights)
    # share one marker, coloured by their pooled ratio, labelled row by row.
    spots = {}
    for row in locations:
        x, y = row["location"][0], row["location"][1]
        spots.setdefault((round(x, 3), round(y, 3)), []).append(row)
    for (x, y), rows in spots.items():
        flips = sum(r["flip"] for r in rows)
        trials = sum(r["trials"] for r in rows)
        ratio = flips / max(trials, 1)
        if len(rows) == 1:
            label = f'{rows[0]["flip"]}/{rows[0]["trials"]}'
        else:
            label = "\n".join(f'{r["flip"]}/{r["trials"]} z {r["location"][2]:.3f}' for r in rows)
        ax.scatter([y], [x], s=500 * len(rows), color=cmap(ratio), edgecolor="black", zorder=3)
        if len(rows) == 1:
            ax.annotate(label, (y, x), ha="center", va="center", fontsize=8, zorder=4)
        else:
            ax.annotate(label, (y, x), xytext=(0, -30), textcoords="offset points", ha="center", va="top",
                        fontsize=7, zorder=4, bbox=dict(boxstyle="round", fc="white", alpha=0.8))
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, 1))
    fig.colorbar(sm, ax=ax, shrink=0.7, label="flip success ratio")
    ax.set_aspect("equal")
    ax.set_xlabel("y (m)")
    ax.set_ylabel("x (m)")
    totals = report.get("totals", {})
    # The scenario's name as written: "$" is not the start of a formula.
    ax.set_title(f'{report.get("scenario", "")}: flips {totals.get("flip", 0)}/{totals.get("trials", 0)}',
                 parse_math=False)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
