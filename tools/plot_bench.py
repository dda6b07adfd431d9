#!/usr/bin/python3
"""Figures of a `lesplan bench` database, like Figure 4 of the LES paper.

usage: plot_bench.py DB --output DIR [--experiment NAME] [--list FILE]

For each experiment (one environment of an experiment file; the latest database row of each name)
writes DIR/<name>.{png,svg} with four panels sharing the time axis, one colour per pipeline:
  best solution cost vs planning time, rewirings vs time, iterations vs time, and the fraction of
  trials that have a solution vs time.
Values are taken on the checkpoint grid k * period (period = the experiment's progress period):
each run contributes its last progress sample at or before the checkpoint (samples are taken just
after each multiple of the period). Curves show the mean over trials, error bars one standard
deviation (drawn at about 12 checkpoints to keep the figure readable).
Runs without a solution yet: the cost curve is solid (with error bars) only where every trial of
the pipeline has a solution; where only some have one, it is dashed and is the mean over the
solved trials; the bottom panel shows the solved fraction. Costs are in the objective's units.
"""
import argparse
import math
import os
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def latest_experiments(conn, name_filter):
    rows = conn.execute(
        "SELECT id, name, environment, timelimit, progress_period FROM experiments ORDER BY id"
    ).fetchall()
    latest = {}
    for eid, name, env, limit, period in rows:
        if name_filter and name_filter not in (name, env, name.split("/")[0]):
            continue
        latest[name] = (eid, name, env, limit, period or 0.05)
    return sorted(latest.values())


def planner_runs(conn, eid):
    planners = conn.execute(
        "SELECT DISTINCT p.id, p.name FROM plannerConfigs p JOIN runs r ON r.plannerid = p.id "
        "WHERE r.experimentid = ? ORDER BY p.id", (eid,)).fetchall()
    out = []
    for pid, pname in planners:
        runs = []
        for (rid,) in conn.execute(
                "SELECT id FROM runs WHERE experimentid = ? AND plannerid = ? ORDER BY trial",
                (eid, pid)):
            samples = conn.execute(
                "SELECT time, best_cost, rewirings, iterations FROM progress WHERE runid = ? "
                "ORDER BY time", (rid,)).fetchall()
            runs.append(samples)
        out.append((pname, runs))
    return out


def on_grid(samples, grid, period):
    """Per checkpoint: (cost or inf, rewirings, iterations) of the last sample at or before it."""
    values = []
    k = 0
    last = (math.inf, 0, 0)
    for t in grid:
        while k < len(samples) and samples[k][0] <= t + period / 2:
            s = samples[k]
            # NULL counters (planners that do not report them, e.g. OMPL's) stay NaN: not drawn.
            last = (math.inf if s[1] is None else s[1],
                    math.nan if s[2] is None else s[2], math.nan if s[3] is None else s[3])
            k += 1
        values.append(last)
    return values


def mean_std(xs):
    if not xs:
        return math.nan, math.nan
    m = sum(xs) / len(xs)
    v = sum((x - m) ** 2 for x in xs) / (len(xs) - 1) if len(xs) > 1 else 0.0
    return m, math.sqrt(v)


def series(runs, grid, period):
    gridded = [on_grid(r, grid, period) for r in runs]
    out = {"cost": [], "cost_sd": [], "all_solved": [], "solved": [], "rew": [], "rew_sd": [],
           "it": [], "it_sd": []}
    for i in range(len(grid)):
        costs = [g[i][0] for g in gridded if math.isfinite(g[i][0])]
        m, s = mean_std(costs)
        out["cost"].append(m)
        out["cost_sd"].append(s)
        out["solved"].append(len(costs) / len(gridded) if gridded else 0.0)
        out["all_solved"].append(bool(gridded) and len(costs) == len(gridded))
        for key, j in (("rew", 1), ("it", 2)):
            m, s = mean_std([g[i][j] for g in gridded])
            out[key].append(m)
            out[key + "_sd"].append(s)
    return out


def draw(ax, grid, mean, sd, colour, label, mask=None, dashed_mask=None):
    step = max(1, len(grid) // 12)
    if dashed_mask is not None:
        xs = [t for t, d in zip(grid, dashed_mask) if d]
        ys = [m for m, d in zip(mean, dashed_mask) if d]
        ax.plot(xs, ys, color=colour, linestyle="--", linewidth=1)
    xs = [t for i, t in enumerate(grid) if mask is None or mask[i]]
    ys = [m for i, m in enumerate(mean) if mask is None or mask[i]]
    es = [e for i, e in enumerate(sd) if mask is None or mask[i]]
    ax.plot(xs, ys, color=colour, label=label, linewidth=1.5)
    ax.errorbar(xs[::step], ys[::step], yerr=es[::step], color=colour, fmt="none", capsize=2,
                linewidth=0.8)


def plot_experiment(conn, exp, output):
    eid, name, env, limit, period = exp
    data = planner_runs(conn, eid)
    n = max(1, int(round(limit / period)))
    grid = [period * (k + 1) for k in range(n)]
    fig, axes = plt.subplots(4, 1, figsize=(7, 10), sharex=True,
                             gridspec_kw={"height_ratios": [3, 2, 2, 1]})
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for idx, (pname, runs) in enumerate(data):
        c = colours[idx % len(colours)]
        s = series(runs, grid, period)
        some = [0 < f < 1 for f in s["solved"]]
        draw(axes[0], grid, s["cost"], s["cost_sd"], c, f"{pname} ({len(runs)} trials)",
             mask=s["all_solved"], dashed_mask=some)
        draw(axes[1], grid, s["rew"], s["rew_sd"], c, pname)
        draw(axes[2], grid, s["it"], s["it_sd"], c, pname)
        axes[3].plot(grid, s["solved"], color=c, label=pname)
    axes[0].set_ylabel("best solution cost")
    axes[0].set_title(f"{name}: mean $\\pm$ 1 std over trials\n"
                      "(dashed: mean over solved trials while some are unsolved)", fontsize=10)
    axes[1].set_ylabel("rewirings")
    axes[2].set_ylabel("iterations")
    axes[3].set_ylabel("solved fraction")
    axes[3].set_ylim(-0.05, 1.05)
    axes[3].set_xlabel("planning time [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    base = os.path.join(output, name.replace("/", "_"))
    files = []
    for ext in ("png", "svg"):
        fig.savefig(f"{base}.{ext}", dpi=120)
        files.append(f"{base}.{ext}")
    plt.close(fig)
    return files


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("database")
    parser.add_argument("--output", required=True)
    parser.add_argument("--experiment", default="")
    parser.add_argument("--list", default="", help="write the paths of the figures here")
    args = parser.parse_args()
    conn = sqlite3.connect(f"file:{args.database}?mode=ro", uri=True)
    exps = latest_experiments(conn, args.experiment)
    if not exps:
        sys.exit(f"plot_bench.py: no experiment in {args.database}")
    os.makedirs(args.output, exist_ok=True)
    files = []
    for exp in exps:
        files += plot_experiment(conn, exp, args.output)
    if args.list:
        with open(args.list, "w") as f:
            f.write("".join(p + "\n" for p in files))
    else:
        for p in files:
            print(f"wrote {p}")


if __name__ == "__main__":
    main()
