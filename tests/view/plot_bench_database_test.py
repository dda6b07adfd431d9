#!/usr/bin/python3
"""plot_bench.py on a real database: `lesplan bench` of a small experiment (potential-2d, two
pipelines, 6 trials of 0.2 s), then the figures:
  - `lesplan plot` writes the experiment's PNG and SVG (and the one-column _paper ones), and the
    PNG is a picture of the expected size that is not blank;
  - the curves' time grid starts before the earliest first solution stored in `runs` (so the
    cost and solved panels show the first solutions) and ends at the budget;
  - the solved fraction at the budget equals the share of runs with a first solution, and each
    pipeline's cost median at the budget lies inside its 95 % interval.

usage: plot_bench_database_test.py LESPLAN TOOLS_DIR WORK_DIR
"""
import math
import os
import shutil
import sqlite3
import subprocess
import sys

from matplotlib import image

EXPERIMENT = """name: figs
time: 0.2
trials: 6
seed: 3
goal_bias: 0.05
period: 0.05
environments: [potential-2d]
pipelines:
  - {name: informed, sampler: informed, processing: rrt-sharp}
  - {name: les, sampler: {name: les, params: {p_les: 0.5}}, processing: rrt-sharp}
"""


def main():
    lesplan, tools, work = sys.argv[1:4]
    sys.path.insert(0, tools)
    import plot_bench  # noqa: E402

    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    exp = os.path.join(work, "figs.yaml")
    with open(exp, "w") as f:
        f.write(EXPERIMENT)
    db = os.path.join(work, "figs.db")
    subprocess.run([lesplan, "bench", exp, "--db", db, "-j", "2", "--quiet"], check=True)
    out = os.path.join(work, "plots")
    subprocess.run([lesplan, "plot", db, "-o", out, "--no-trees"], check=True)
    failures = []
    png = os.path.join(out, "figs_potential-2d.png")
    for path in (png, os.path.join(out, "figs_potential-2d.svg"),
                 os.path.join(out, "figs_potential-2d_paper.png"),
                 os.path.join(out, "figs_potential-2d_paper.svg")):
        if not os.path.isfile(path):
            failures.append(f"no {path}")
    if not failures:
        pixels = image.imread(png)
        if pixels.shape[0] < 1000 or pixels.shape[1] < 700:
            failures.append(f"the PNG is {pixels.shape[1]} x {pixels.shape[0]} pixels")
        if float(pixels[:, :, :3].std()) < 0.05:
            failures.append("the PNG is blank")

    conn = sqlite3.connect(db)
    exp_row = plot_bench.latest_experiments(conn, "")[0]
    _, _, _, limit, period = exp_row
    data = plot_bench.planner_runs(conn, exp_row[0])
    grid = plot_bench.time_grid(data, limit, period)
    firsts = [t for (t,) in conn.execute("SELECT first_solution_time FROM runs")
              if t is not None and math.isfinite(t)]
    print(f"grid {grid[0]:.3g} .. {grid[-1]:.3g} s; first solutions from {min(firsts):.3g} s")
    if not firsts or not grid[0] < min(firsts):
        failures.append(f"the grid starts at {grid[0]}, not before the first solution")
    if not limit <= grid[-1] <= limit + period:
        failures.append(f"the grid ends at {grid[-1]}, not at the budget {limit}")
    for name, runs in data:
        s = plot_bench.median_series(runs, grid)
        solved = sum(1 for r in runs if r["first"] is not None) / len(runs)
        if s["solved"][-1] != solved:
            failures.append(f"{name}: solved fraction {s['solved'][-1]} at the end, not {solved}")
        lo, med, hi = s["cost_lo"][-1], s["cost_med"][-1], s["cost_hi"][-1]
        if not lo <= med <= hi:
            failures.append(f"{name}: the median {med} is outside its interval [{lo}, {hi}]")
    if failures:
        print("FAIL:\n  " + "\n  ".join(failures))
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
