#!/usr/bin/python3
"""Figures of `lesplan plan --out DIR` runs.

usage: plot_plan.py RUN_DIR [RUN_DIR ...] --output DIR [--linear-time]

Writes DIR/cost_vs_time.{png,svg} (best cost over planning time, one line per run, on a
logarithmic time axis unless --linear-time: most of the progress happens early) and, for each
2-D run, RUN_DIR/tree.{png,svg}: the state-cost map, the tree (grey) and the best path (red), like
Fig. 2 of the LES paper.
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def plot_costs(runs, output, log_time=True):
    fig, ax = plt.subplots(figsize=(6, 4))
    for run_dir, summary in runs:
        trace = summary["trace"]
        if not trace:
            continue
        t = [p["time"] for p in trace] + [summary["planning_time"]]
        c = [p["cost"] for p in trace] + [trace[-1]["cost"]]
        label = f'{summary["sampler"]} + {summary["processing"]} (seed {summary["seed"]})'
        ax.step(t, c, where="post", label=label)
    if log_time and any(p["time"] > 0 for _, summary in runs for p in summary["trace"]):
        ax.set_xscale("log")
        ax.set_xlabel("planning time [s], log scale")
    else:
        ax.set_xlabel("planning time [s]")
    ax.set_ylabel("best solution cost [objective units]")
    ax.set_title(runs[0][1]["env"])
    ax.grid(True, alpha=0.3, which="both")
    # Below the axes: the legend never hides a curve.
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.16), frameon=False)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(output, f"cost_vs_time.{ext}"), dpi=120)
    plt.close(fig)


def plot_tree(run_dir, summary):
    fig, ax = plt.subplots(figsize=(6, 6.4))
    costmap = os.path.join(run_dir, "costmap.csv")
    if os.path.exists(costmap):
        rows = read_csv(costmap)
        n = int(round(math.sqrt(len(rows))))
        grid = [[0.0] * n for _ in range(n)]
        for k, r in enumerate(rows):
            grid[k % n][k // n] = float(r["cost"])
        lo, hi = summary["lower"], summary["upper"]
        im = ax.imshow(grid, origin="lower", extent=(lo[0], hi[0], lo[1], hi[1]), cmap="gray",
                       interpolation="bilinear")
        fig.colorbar(im, ax=ax, fraction=0.046, pad=0.04, label="state cost C(x)")
    tree = read_csv(os.path.join(run_dir, "tree.csv"))
    pos = [(float(r["x0"]), float(r["x1"])) for r in tree]
    segments = [(pos[int(r["parent"])], pos[i]) for i, r in enumerate(tree) if int(r["parent"]) >= 0]
    ax.add_collection(LineCollection(segments, colors="tab:cyan", linewidths=0.4, alpha=0.7))
    path = read_csv(os.path.join(run_dir, "path.csv"))
    if path:
        ax.plot([float(p["x0"]) for p in path], [float(p["x1"]) for p in path], "r-", lw=2,
                label=f'best path, cost {summary["best_cost"]:.3f}')
    ax.plot(*summary["start"][:2], "go", ms=8, label="start")
    ax.plot(*summary["goal"][:2], "m*", ms=12, label="goal")
    # Below the axes: the legend never hides the tree or the path.
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=3, fontsize=8,
              frameon=False)
    ax.set_xlabel("x0 (state coordinate, environment units)", fontsize=9)
    ax.set_ylabel("x1 (state coordinate, environment units)", fontsize=9)
    ax.set_title(f'{summary["env"]}: {summary["sampler"]} + {summary["processing"]}, '
                 f'{summary["vertices"]} vertices')
    ax.set_xlim(summary["lower"][0], summary["upper"][0])
    ax.set_ylim(summary["lower"][1], summary["upper"][1])
    ax.set_aspect("equal")
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(run_dir, f"tree.{ext}"), dpi=120)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="directories written by lesplan plan --out")
    parser.add_argument("--output", required=True, help="directory for cost_vs_time.*")
    parser.add_argument("--linear-time", action="store_true",
                        help="a linear time axis for cost_vs_time (default: logarithmic)")
    args = parser.parse_args()
    runs = []
    for run_dir in args.runs:
        path = os.path.join(run_dir, "summary.json")
        try:
            with open(path) as f:
                runs.append((run_dir, json.load(f)))
        except (OSError, ValueError) as e:
            sys.exit(f"plot_plan: error: cannot read {path}: {e}")
    os.makedirs(args.output, exist_ok=True)
    plot_costs(runs, args.output, not args.linear_time)
    for run_dir, summary in runs:
        if summary["dimension"] == 2:
            plot_tree(run_dir, summary)


if __name__ == "__main__":
    main()
