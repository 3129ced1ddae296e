#!/usr/bin/env python3
"""A robustness map of the grill from a run's report.json (top view, world
frame, x away from the robot, +y to the left): the grill's top, where a
burger can be planned for, the robot base and the overhead camera's view;
each location a cell coloured by its flip rate, labelled k/n with the stage
that failed most; a second panel the width of each rate's 95 % Wilson score
interval, labelled with the interval.

usage: plot_map.py REPORT.json OUT.png
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

Z95 = 1.959963984540054


def wilson(k, n):
    """The 95 % Wilson score interval of k of n (common/proportion.h's)."""
    if n <= 0:
        return 0.0, 1.0
    z2 = Z95 * Z95
    centre = (k + 0.5 * z2) / (n + z2)
    half = Z95 * math.sqrt(k * (n - k) / n + 0.25 * z2) / (n + z2)
    return max(0.0, centre - half), min(1.0, centre + half)


def spots_of(report):
    """Rows at the same x-y (Table I lists (0.64, -0.33) at two grill
    heights) pooled into one spot: (x, y, flips, trials, failures)."""
    spots = {}
    for row in report.get("locations", []):
        x, y = row["location"][0], row["location"][1]
        s = spots.setdefault((round(x, 4), round(y, 4)), {"flip": 0, "trials": 0, "failures": {}})
        s["flip"] += row.get("flip", 0)
        s["trials"] += row.get("trials", 0)
        for stage, n in row.get("failures", {}).items():
            s["failures"][stage] = s["failures"].get(stage, 0) + n
    return spots


def cell_size(points):
    """Width (along x) and height (along y) of cells that do not overlap: a
    full grid's spacing, else 90 % of the closest pair's Chebyshev distance."""
    xs = sorted({p[0] for p in points})
    ys = sorted({p[1] for p in points})

    def spacing(v):
        return min(b - a for a, b in zip(v, v[1:])) if len(v) > 1 else None

    if len(xs) * len(ys) == len(points):
        dx, dy = spacing(xs), spacing(ys)
        dx = dx if dx is not None else (dy if dy is not None else 0.1)
        dy = dy if dy is not None else dx
        return min(dx, 0.15), min(dy, 0.15)
    d = min((max(abs(a[0] - b[0]), abs(a[1] - b[1])) for i, a in enumerate(points) for b in points[i + 1:]),
            default=0.1)
    d = min(0.9 * d, 0.15)
    return d, d


def draw_kitchen(ax, report, spots):
    """The grill, the reachable box, the camera's view (clipped to the axes)
    and the robot base, or an arrow towards it when it lies off the view;
    sets the limits to the grill and the locations."""
    kitchen = report.get("kitchen") or {}
    grill = kitchen.get("grill") or report.get("grill")
    xs = [x for x, _ in spots]
    ys = [y for _, y in spots]
    if grill:
        (x0, x1), (y0, y1) = grill["x_m"], grill["y_m"]
        ax.add_patch(patches.Rectangle((y0, x0), y1 - y0, x1 - x0, facecolor="0.88", edgecolor="0.3", zorder=1,
                                       label="grill top"))
        xs += [x0, x1]
        ys += [y0, y1]
    if not xs:
        xs, ys = [0.5, 1.0], [-0.5, 0.5]
    lo_x, hi_x, lo_y, hi_y = min(xs) - 0.06, max(xs) + 0.06, min(ys) - 0.06, max(ys) + 0.06
    ax.set_xlim(hi_y, lo_y)  # +y to the left: the view from behind the robot, x up
    ax.set_ylim(lo_x, hi_x)
    reach = kitchen.get("reach")
    if reach:
        (x0, x1), (y0, y1) = reach["x_m"], reach["y_m"]
        ax.add_patch(patches.Rectangle((y0, x0), y1 - y0, x1 - x0, fill=False, edgecolor="0.4", linestyle="--",
                                       zorder=2, label="burger centre reachable"))
    camera = kitchen.get("camera") or {}
    footprint = camera.get("footprint_m")
    if footprint:
        view = patches.Polygon([(p[1], p[0]) for p in footprint], closed=True, fill=False, edgecolor="tab:blue",
                               linestyle=":", linewidth=2, zorder=2)
        corners = [(y, x) for x in (lo_x, hi_x) for y in (lo_y, hi_y)]
        whole = all(view.get_path().contains_point(c) for c in corners)
        view.set_label("overhead camera's view" + (" (all of this plot)" if whole else ""))
        ax.add_patch(view)
    base = kitchen.get("robot_base_m")
    if base:
        if lo_x <= base[0] <= hi_x and lo_y <= base[1] <= hi_y:
            ax.plot([base[1]], [base[0]], marker="s", markersize=12, color="0.2", zorder=3, linestyle="none",
                    label="robot base")
        else:
            y = min(max(base[1], lo_y + 0.03), hi_y - 0.03)
            ax.annotate(f"robot base ({base[0]:.2f}, {base[1]:.2f}) m", xy=(y, lo_x), xytext=(y, lo_x + 0.045),
                        ha="center", va="bottom", fontsize=8, zorder=6,
                        arrowprops=dict(arrowstyle="->", color="0.2"))


def draw_cells(ax, spots, w, h, value, text, cmap, norm, fontsize, dark_above):
    for (x, y), s in spots.items():
        v = value(s)
        ax.add_patch(patches.Rectangle((y - h / 2, x - w / 2), h, w, facecolor=cmap(norm(v)),
                                       edgecolor="black", linewidth=0.5, zorder=4))
        ax.text(y, x, text(s), ha="center", va="center", fontsize=fontsize, zorder=5,
                color="white" if dark_above is not None and v > dark_above else "black")


def label_rate(s):
    text = f'{s["flip"]}/{s["trials"]}'
    if s["failures"]:
        stage, n = max(s["failures"].items(), key=lambda kv: (kv[1], kv[0]))
        text += f"\n{stage} {n}"
    return text


def label_interval(s):
    lo, hi = wilson(s["flip"], s["trials"])
    return f"{100 * lo:.0f}-\n{100 * hi:.0f} %"


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[1]) as f:
        report = json.load(f)
    spots = spots_of(report)
    fig, axes = plt.subplots(2, 1, figsize=(10, 12))
    w, h = cell_size(list(spots.keys())) if spots else (0.1, 0.1)
    panels = [
        (axes[0], "flip rate (k/n; most frequent failed stage)", lambda s: s["flip"] / max(s["trials"], 1),
         label_rate, plt.get_cmap("RdYlGn"), plt.Normalize(0, 1), "flip success rate", None),
        (axes[1], "width of the 95 % Wilson score interval", lambda s: (lambda lo, hi: hi - lo)(
            *wilson(s["flip"], s["trials"])), label_interval, plt.get_cmap("Purples"), plt.Normalize(0, 1),
         "interval width (hi - lo)", 0.55),
    ]
    for ax, title, value, text, cmap, norm, bar, dark_above in panels:
        draw_kitchen(ax, report, spots)
        ax.set_aspect("equal")
        ax.set_xlabel("y (m), world")
        ax.set_ylabel("x (m), world")
        ax.set_title(title, fontsize=10)
        fig.colorbar(plt.cm.ScalarMappable(cmap=cmap, norm=norm), ax=ax, shrink=0.6, label=bar)
    axes[0].legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=4, fontsize=8, framealpha=0.9)
    totals = report.get("totals", {})
    k, n = totals.get("flip", 0), totals.get("trials", 0)
    lo, hi = wilson(k, n)
    # The scenario's name as written: "$" is not the start of a formula.
    fig.suptitle(f'{report.get("scenario", "")}: flips {k}/{n} ({100 * lo:.1f}-{100 * hi:.1f} %, 95 % Wilson)',
                 parse_math=False)
    fig.tight_layout()
    # Cell text sized to the cell as drawn: two lines in about 70 % of its height.
    (px0, py0), (px1, py1) = axes[0].transData.transform([(0, 0), (h, w)])
    cell_pt = min(abs(px1 - px0), abs(py1 - py0)) * 72 / fig.dpi
    fontsize = max(4.0, min(11.0, 0.3 * cell_pt))
    for ax, title, value, text, cmap, norm, bar, dark_above in panels:
        draw_cells(ax, spots, w, h, value, text, cmap, norm, fontsize, dark_above)
    fig.savefig(argv[2], dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
