#!/usr/bin/env python3
"""A sweep's success rates against its levels: one field, each stage's rate
against the level with its 95 % (Wilson) interval; two fields, a heat map per
stage with the rate and the interval in each cell.

usage: plot_sweep.py SWEEP.json OUT.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NOTE = "95 % Wilson intervals; levels share their draws trial by trial (common random numbers)"


def rate(p):
    return p["rate"] if p["trials"] > 0 and p["rate"] is not None else float("nan")


def numeric(levels):
    """The levels as numbers, or None when one of them is not a number."""
    try:
        return [float(x) for x in levels]
    except ValueError:
        return None


def one_field(sweep, fig):
    ax = fig.add_subplot(1, 1, 1)
    levels = sweep["levels"][0]
    stages = sweep["stages"]
    # Numeric levels on a numeric axis (uneven steps stay uneven); others
    # (true/false, ranges) as categories.
    values = numeric(levels)
    at = values if values is not None else list(range(len(levels)))
    span = (max(at) - min(at)) if len(at) > 1 else 1.0
    width = 0.015 * span
    for k, stage in enumerate(stages):
        xs, ys, lo, hi = [], [], [], []
        for i, cell in enumerate(sweep["cells"]):
            p = cell["stages"][stage]
            xs.append(at[i] + (k - (len(stages) - 1) / 2) * width)
            ys.append(rate(p))
            lo.append(max(0.0, ys[-1] - p["lo"]) if p["trials"] else 0)
            hi.append(max(0.0, p["hi"] - ys[-1]) if p["trials"] else 0)
        ax.errorbar(xs, ys, yerr=[lo, hi], fmt="o-", capsize=4, label=stage)
    ax.set_xticks(at)
    ax.set_xticklabels(levels)
    for threshold in (0.9, 0.5):
        ax.axhline(threshold, color="grey", linestyle=":", linewidth=1)
    ax.set_xlabel(sweep["fields"][0])
    ax.set_ylabel("success rate")
    ax.set_ylim(-0.05, 1.05)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left")


def two_fields(sweep, fig):
    rows, cols = sweep["levels"]
    stages = sweep["stages"]
    cmap = plt.get_cmap("RdYlGn")
    for k, stage in enumerate(stages):
        ax = fig.add_subplot(1, len(stages), k + 1)
        grid = [[float("nan")] * len(cols) for _ in rows]
        for n, cell in enumerate(sweep["cells"]):
            i, j = divmod(n, len(cols))
            p = cell["stages"][stage]
            grid[i][j] = rate(p)
            text = "-" if not p["trials"] else "%d/%d\n[%.2f, %.2f]" % (p["successes"], p["trials"], p["lo"], p["hi"])
            ax.text(j, i, text, ha="center", va="center", fontsize=9)
        image = ax.imshow(grid, cmap=cmap, vmin=0, vmax=1, origin="lower", aspect="auto")
        ax.set_xticks(range(len(cols)))
        ax.set_xticklabels(cols)
        ax.set_yticks(range(len(rows)))
        ax.set_yticklabels(rows)
        ax.set_xlabel(sweep["fields"][1])
        if k == 0:
            ax.set_ylabel(sweep["fields"][0])
        ax.set_title(stage)
    fig.colorbar(image, ax=fig.axes, shrink=0.8, label="success rate")


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[1]) as f:
        sweep = json.load(f)
    two = len(sweep["fields"]) == 2
    fig = plt.figure(figsize=(4.2 * len(sweep["stages"]) + 1 if two else 8, 4.5 if two else 5))
    (two_fields if two else one_field)(sweep, fig)
    fig.suptitle("%s: %s\n%s" % (sweep["scenario"], " x ".join(sweep["fields"]), NOTE), fontsize=10, y=1.06 if two else 0.98)
    fig.savefig(argv[2], dpi=110, bbox_inches="tight")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
