#!/usr/bin/python3
"""Figures of a `lesplan bench` database, like Figure 4 of the LES paper.

usage: plot_bench.py DB --output DIR [--experiment NAME] [--list FILE] [--stat median|mean]
                     [--log-time cost|all|none]

For each experiment (one environment of an experiment file; the latest database row of each name)
writes DIR/<name>.{png,svg} (the name as one safe file name: safe_path_component) with four panels,
one colour per pipeline:
  best solution cost vs planning time, rewirings vs time, iterations vs time, and the fraction of
  trials that have a solution vs time.
Values are taken on the checkpoint grid k * period (period = the experiment's progress period):
each run contributes its last progress sample at or before the checkpoint (samples are taken just
after each multiple of the period).
--stat median (the default, as report.md's tables): curves show the median over trials, bands the
interquartile range (quartiles interpolated linearly between order statistics, as report.md's);
a run without a solution yet counts as +inf cost, as in report.md, so the median is drawn once
more than half of the trials have a solution and the band reaches the top of the panel while the
third quartile is still +inf.
--stat mean: curves show the mean over trials, error bars one standard deviation (drawn at about
12 checkpoints); the cost curve is solid (with error bars) only where every trial of the pipeline
has a solution; where only some have one, it is dashed and is the mean over the solved trials.
--log-time: which panels have a logarithmic time axis (default: the cost panel, where most of the
progress happens in the first checkpoints; the counters grow about linearly in time).
The bottom panel shows the solved fraction. Costs are in the objective's units.
"""
import argparse
import math
import os
import sqlite3
import string
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


MAX_PATH_COMPONENT = 80
KEPT_AS_IS = frozenset(string.ascii_letters + string.digits + "-+=,.:@[]%")


def fnv1a_hex(data):
    """64-bit FNV-1a of the bytes, as 16 lowercase hex digits (lesplan's fnv1aHex)."""
    h = 14695981039346656037
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


def safe_path_component(name):
    """The name as one safe path component: lesplan::bench::safePathComponent (output_paths.h).

    '/' becomes '_'; letters, digits and -+=,.:@[]% are kept; any other change (another
    character, a '_' of the name, a leading '.', a '.' after a '.', an empty or too long name)
    puts '_' there (or truncates) and appends '~' and 8 hex digits of the name's FNV-1a hash."""
    data = name.encode("utf-8", "surrogateescape")
    changed = len(data) == 0 or len(data) > MAX_PATH_COMPONENT
    out = []
    for b in data[:MAX_PATH_COMPONENT]:
        c = chr(b)
        bad_dot = c == "." and (not out or out[-1] == ".")
        if c == "/":
            out.append("_")
        elif c in KEPT_AS_IS and not bad_dot:
            out.append(c)
        else:
            out.append("_")
            changed = True
    text = "".join(out) or "_"
    if changed:
        text += "~" + fnv1a_hex(data)[:8]
    return text


def inside(root, path):
    """`path`, once it is checked to lie strictly inside `root` (symbolic links resolved)."""
    r = os.path.realpath(root)
    p = os.path.realpath(path)
    if p == r or os.path.commonpath([r, p]) != r:
        sys.exit(f"plot_bench.py: refusing to write '{path}': not inside '{root}'")
    return path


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


def quantile(values, q):
    """The q-quantile, linear between order statistics (as report.md's); +inf when it would
    interpolate towards +inf; NaN for no values."""
    v = sorted(values)
    if not v:
        return math.nan
    h = (len(v) - 1) * min(1.0, max(0.0, q))
    lo = int(math.floor(h))
    hi = min(lo + 1, len(v) - 1)
    frac = h - lo
    if frac == 0.0 or v[lo] == v[hi]:
        return v[lo]
    if math.isinf(v[hi]):
        return v[hi]
    return v[lo] + frac * (v[hi] - v[lo])


def quartiles(xs):
    """(Q1, median, Q3) of the values that are not NaN."""
    xs = [x for x in xs if not math.isnan(x)]
    return quantile(xs, 0.25), quantile(xs, 0.5), quantile(xs, 0.75)


def median_series(runs, grid, period):
    """Per checkpoint: the quartiles of cost (unsolved = +inf), rewirings and iterations."""
    gridded = [on_grid(r, grid, period) for r in runs]
    out = {"solved": []}
    for key in ("cost", "rew", "it"):
        for part in ("q1", "med", "q3"):
            out[f"{key}_{part}"] = []
    for i in range(len(grid)):
        costs = [g[i][0] for g in gridded]
        out["solved"].append(sum(1 for c in costs if math.isfinite(c)) / len(gridded)
                             if gridded else 0.0)
        for key, j in (("cost", 0), ("rew", 1), ("it", 2)):
            q1, med, q3 = quartiles([g[i][j] for g in gridded])
            out[f"{key}_q1"].append(q1)
            out[f"{key}_med"].append(med)
            out[f"{key}_q3"].append(q3)
    return out


def draw_median(ax, grid, s, key, colour, label, bands):
    """The median where it is finite; the interquartile band is drawn by fill_bands."""
    med = [m if math.isfinite(m) else math.nan for m in s[f"{key}_med"]]
    ax.plot(grid, med, color=colour, label=label, linewidth=1.5)
    bands.append((ax, grid, s[f"{key}_q1"], s[f"{key}_q3"], colour))


def fill_bands(bands):
    """Draws the bands once the panels' limits are known (an infinite Q3 reaches the top)."""
    tops = {}
    for ax, grid, q1, q3, colour in bands:
        top = tops.setdefault(ax, ax.get_ylim()[1])
        lo = [a if math.isfinite(a) else math.nan for a in q1]
        hi = [min(b, top) if not math.isnan(b) else math.nan for b in q3]
        ax.fill_between(grid, lo, hi, color=colour, alpha=0.18, linewidth=0)
    for ax, top in tops.items():
        ax.set_ylim(top=top)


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


def plot_experiment(conn, exp, output, stat="median", log_time="cost"):
    eid, name, env, limit, period = exp
    data = planner_runs(conn, eid)
    n = max(1, int(round(limit / period)))
    grid = [period * (k + 1) for k in range(n)]
    fig, axes = plt.subplots(4, 1, figsize=(7, 10), gridspec_kw={"height_ratios": [3, 2, 2, 1]})
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    bands = []
    for idx, (pname, runs) in enumerate(data):
        c = colours[idx % len(colours)]
        label = f"{pname} ({len(runs)} trials)"
        if stat == "median":
            s = median_series(runs, grid, period)
            draw_median(axes[0], grid, s, "cost", c, label, bands)
            draw_median(axes[1], grid, s, "rew", c, pname, bands)
            draw_median(axes[2], grid, s, "it", c, pname, bands)
        else:
            s = series(runs, grid, period)
            some = [0 < f < 1 for f in s["solved"]]
            draw(axes[0], grid, s["cost"], s["cost_sd"], c, label, mask=s["all_solved"],
                 dashed_mask=some)
            draw(axes[1], grid, s["rew"], s["rew_sd"], c, pname)
            draw(axes[2], grid, s["it"], s["it_sd"], c, pname)
        axes[3].plot(grid, s["solved"], color=c, label=pname)
    for i, ax in enumerate(axes):
        if log_time == "all" or (log_time == "cost" and i == 0):
            ax.set_xscale("log")
            ax.set_xlim(grid[0], grid[-1])
        else:
            ax.set_xlim(0, grid[-1])
    fill_bands(bands)
    axes[0].set_ylabel("best solution cost")
    if stat == "median":
        title = (f"{name}: median and interquartile range over trials\n"
                 "(unsolved runs count as +inf cost, as in report.md)")
    else:
        title = (f"{name}: mean $\\pm$ 1 std over trials\n"
                 "(dashed: mean over solved trials while some are unsolved)")
    axes[0].set_title(title, fontsize=10)
    axes[1].set_ylabel("rewirings")
    axes[2].set_ylabel("iterations")
    axes[3].set_ylabel("solved fraction")
    axes[3].set_ylim(-0.05, 1.05)
    for ax in axes:
        log = ax.get_xscale() == "log"
        ax.set_xlabel("planning time [s]" + (", log scale" if log else ""), fontsize=8)
        ax.grid(True, alpha=0.3, which="both" if log else "major")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    base = os.path.join(output, safe_path_component(name))
    files = []
    for ext in ("png", "svg"):
        fig.savefig(inside(output, f"{base}.{ext}"), dpi=120)
        files.append(f"{base}.{ext}")
    plt.close(fig)
    return files


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("database")
    parser.add_argument("--output", required=True)
    parser.add_argument("--experiment", default="")
    parser.add_argument("--list", default="", help="write the paths of the figures here")
    parser.add_argument("--stat", choices=("median", "mean"), default="median",
                        help="median with interquartile bands (as report.md) or mean +- 1 std")
    parser.add_argument("--log-time", choices=("cost", "all", "none"), default="cost",
                        help="panels with a logarithmic time axis")
    args = parser.parse_args()
    conn = sqlite3.connect(f"file:{args.database}?mode=ro", uri=True)
    exps = latest_experiments(conn, args.experiment)
    if not exps:
        sys.exit(f"plot_bench.py: no experiment in {args.database}")
    os.makedirs(args.output, exist_ok=True)
    files = []
    for exp in exps:
        files += plot_experiment(conn, exp, args.output, args.stat, args.log_time)
    if args.list:
        with open(args.list, "w") as f:
            f.write("".join(p + "\n" for p in files))
    else:
        for p in files:
            print(f"wrote {p}")


if __name__ == "__main__":
    main()
