#!/usr/bin/python3
"""Figures of a `lesplan bench` database, like Figure 4 of the LES paper.

usage: plot_bench.py DB --output DIR [--experiment NAME] [--list FILE] [--stat median|mean]
                     [--log-time cost|all|none]

For each experiment (one environment of an experiment file; the latest database row of each name)
writes DIR/<name>.{png,svg} (the name as one safe file name: safe_path_component) with four panels,
one colour per pipeline, the legend between the title and the panels:
  best solution cost vs planning time, rewirings vs time, iterations vs time, and the fraction of
  trials that have a solution by time t;
and DIR/<name>_paper.{png,svg}: the cost and solved panels alone, one column (3.5 in) wide, with
one time axis and the legend below.
Each run is a step function of time: its first solution (runs.first_solution_time and _cost) and
its progress samples (taken just after each multiple of the experiment's progress period); between
the first solution and the next sample it keeps the first solution's cost (an upper bound of the
cost then; the median is dotted before the first progress sample). The curves are taken on
a grid of times evenly spaced in log time from a bit before the earliest first solution of the
experiment to the budget, with the checkpoints k * period added; so the cost and solved panels
start where the first solutions are (~1e-4 s for the small problems), not at the first checkpoint.
--stat median (the default): curves show the median over trials (as report.md's), bands the 95 %
confidence interval of the median from order statistics: [X(j), X(n+1-j)] with the largest j such
that P(j <= B <= n - j) >= 0.95 for B ~ Binomial(n, 1/2) (the nonparametric interval of a
quantile, Conover 1999, Sec. 3.2); fewer than 6 trials give no such interval and no band. A run
without a solution yet counts as +inf cost, as in report.md, so the median is drawn once more than
half of the trials have a solution and the band reaches the top of the panel while its upper order
statistic is still +inf.
--stat mean: curves show the mean over trials, error bars one standard deviation (drawn at about
12 times); the cost curve is solid (with error bars) only where every trial of the pipeline has a
solution; where only some have one, it is dashed and is the mean over the solved trials.
--log-time: which panels have a logarithmic time axis (default "cost": the cost and solved panels,
which follow the first solutions, when the grid spans at least a decade of time; the counters
grow about linearly in time). Costs are in the objective's units.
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
    """Per planner configuration of the experiment: (name, runs); a run is a dict with
    "first": (first-solution time, cost) or None, and "samples": its progress rows
    (time, best cost, rewirings, iterations) in time order."""
    planners = conn.execute(
        "SELECT DISTINCT p.id, p.name FROM plannerConfigs p JOIN runs r ON r.plannerid = p.id "
        "WHERE r.experimentid = ? ORDER BY p.id", (eid,)).fetchall()
    out = []
    for pid, pname in planners:
        runs = []
        for rid, ftime, fcost in conn.execute(
                "SELECT id, first_solution_time, first_solution_cost FROM runs "
                "WHERE experimentid = ? AND plannerid = ? ORDER BY trial", (eid, pid)).fetchall():
            samples = conn.execute(
                "SELECT time, best_cost, rewirings, iterations FROM progress WHERE runid = ? "
                "ORDER BY time", (rid,)).fetchall()
            first = None
            if finite(ftime) and ftime >= 0:
                first = (ftime, fcost if finite(fcost) else first_sample_cost(samples))
            runs.append({"first": first, "samples": samples})
        out.append((pname, runs))
    return out


def finite(x):
    return x is not None and math.isfinite(x)


def first_sample_cost(samples):
    """The first finite best cost of the progress samples (+inf without one)."""
    return next((s[1] for s in samples if finite(s[1])), math.inf)


def events(run):
    """The run's values as a step function: (time, cost or None, rewirings, iterations) in time
    order; None leaves the value as it was (the first solution gives a cost only)."""
    ev = [(s[0], math.inf if s[1] is None else s[1],
           math.nan if s[2] is None else s[2], math.nan if s[3] is None else s[3])
          for s in run["samples"]]
    if run["first"] is not None:
        ev.append((run["first"][0], run["first"][1], None, None))
    ev.sort(key=lambda e: e[0])
    return ev


def on_grid(run, grid):
    """Per time of `grid` (ascending): (best cost or +inf, rewirings, iterations) of the run at
    that time: the last progress sample or first solution at or before it. Counters are 0 before
    the first sample; NULL counters (planners that do not report them, e.g. OMPL's) stay NaN."""
    ev = events(run)
    values = []
    k = 0
    cost, rew, it = math.inf, 0, 0
    for t in grid:
        while k < len(ev) and ev[k][0] <= t:
            e = ev[k]
            if e[1] is not None and math.isfinite(e[1]):
                cost = min(cost, e[1])  # a sample without a cost does not undo a solution
            if e[2] is not None:
                rew, it = e[2], e[3]
            k += 1
        values.append((cost, rew, it))
    return values


def solved_fraction(runs, grid):
    """Per time of `grid`: the fraction of runs whose first solution came at or before it."""
    times = sorted(r["first"][0] for r in runs if r["first"] is not None)
    out = []
    k = 0
    for t in grid:
        while k < len(times) and times[k] <= t:
            k += 1
        out.append(k / len(runs) if runs else 0.0)
    return out


def time_grid(data, limit, period, points=400):
    """The times at which the curves are evaluated: `points` times evenly spaced in log time from
    a bit before the earliest first solution of the experiment (the first checkpoint without one)
    to the budget (or the last sample, if a little later), and the checkpoints k * period."""
    firsts = [r["first"][0] for _, runs in data for r in runs
              if r["first"] is not None and r["first"][0] > 0]
    last = max([limit] + [s[0] for _, runs in data for r in runs for s in r["samples"]
                          if s[0] <= limit + period])
    lo = min(firsts) / 1.25 if firsts else period
    ratio = last / lo
    grid = {lo * ratio ** (i / (points - 1)) for i in range(points)}
    grid.update(period * (k + 1) for k in range(max(1, int(round(limit / period)))))
    grid.add(last)
    return sorted(t for t in grid if lo <= t <= last)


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


CONFIDENCE = 0.95


def median_interval_ranks(n, level=CONFIDENCE):
    """1-based ranks (j, k) of the order statistics X(1) <= ... <= X(n) of n independent samples
    such that [X(j), X(k)] is a confidence interval of the median at `level`: the number B of
    samples below the median is Binomial(n, 1/2), and X(j) <= median < X(k) exactly when
    j <= B < k, so the coverage is P(j <= B < k). The ranks are symmetric (k = n + 1 - j) with the
    largest j whose coverage is at least `level` (the narrowest such interval); None when even
    [X(1), X(n)] covers less (n <= 5 at 95 %). Exact integer arithmetic.
    Reference: Conover 1999, Practical Nonparametric Statistics, 3rd ed., Sec. 3.2 (confidence
    interval for a quantile)."""
    if n < 1:
        return None
    total = 2 ** n
    num, den = fraction_of(level)
    best = None
    inside = total  # sum of C(n, i) for j <= i <= n - j, starting at j = 0
    for j in range(1, n // 2 + 1):
        inside -= 2 * math.comb(n, j - 1)
        if inside * den >= num * total:
            best = (j, n + 1 - j)
        else:
            break
    return best


def fraction_of(level):
    """`level` as an exact fraction (numerator, denominator) of integers."""
    from fractions import Fraction
    f = Fraction(str(level))
    return f.numerator, f.denominator


def median_interval(xs, level=CONFIDENCE):
    """(lower, median, upper) of the values that are not NaN: the median (as quantile(xs, 0.5))
    and the order statistics of median_interval_ranks (NaN, NaN when there are too few values
    for the interval); +inf values (unsolved runs) are ordinary, largest values."""
    v = sorted(x for x in xs if not math.isnan(x))
    ranks = median_interval_ranks(len(v), level)
    med = quantile(v, 0.5)
    if ranks is None:
        return math.nan, med, math.nan
    return v[ranks[0] - 1], med, v[ranks[1] - 1]


def median_series(runs, grid):
    """Per time of `grid`: the median of cost (unsolved = +inf), rewirings and iterations with
    the 95 % confidence interval of the median (keys cost_lo, cost_med, cost_hi, ...), and the
    solved fraction."""
    gridded = [on_grid(r, grid) for r in runs]
    out = {"solved": solved_fraction(runs, grid)}
    for key in ("cost", "rew", "it"):
        for part in ("lo", "med", "hi"):
            out[f"{key}_{part}"] = []
    for i in range(len(grid)):
        for key, j in (("cost", 0), ("rew", 1), ("it", 2)):
            lo, med, hi = median_interval([g[i][j] for g in gridded])
            out[f"{key}_lo"].append(lo)
            out[f"{key}_med"].append(med)
            out[f"{key}_hi"].append(hi)
    return out


def draw_median(ax, grid, s, key, colour, label, bands, sampled_from=0.0):
    """The median where it is finite, dotted before `sampled_from` (the first progress sample:
    before it the values come from the first solutions only); the band of the confidence
    interval is drawn by fill_bands."""
    med = [m if math.isfinite(m) else math.nan for m in s[f"{key}_med"]]
    split = next((i for i, t in enumerate(grid) if t >= sampled_from), len(grid))
    solid = [math.nan if i < split else m for i, m in enumerate(med)]
    dotted = [m if i <= split else math.nan for i, m in enumerate(med)]
    ax.plot(grid, dotted, color=colour, linewidth=1.2, linestyle=":")
    ax.plot(grid, solid, color=colour, label=label, linewidth=1.5)
    bands.append((ax, grid, s[f"{key}_lo"], s[f"{key}_hi"], colour))


def fill_bands(bands):
    """Draws the bands once the panels' limits are known (an infinite upper bound reaches the
    top)."""
    tops = {}
    for ax, grid, lo_values, hi_values, colour in bands:
        top = tops.setdefault(ax, ax.get_ylim()[1])
        lo = [a if math.isfinite(a) else math.nan for a in lo_values]
        hi = [min(b, top) if not math.isnan(b) else math.nan for b in hi_values]
        ax.fill_between(grid, lo, hi, color=colour, alpha=0.18, linewidth=0)
    for ax, top in tops.items():
        ax.set_ylim(top=top)


def series(runs, grid):
    gridded = [on_grid(r, grid) for r in runs]
    out = {"cost": [], "cost_sd": [], "all_solved": [], "some_solved": [], "rew": [],
           "rew_sd": [], "it": [], "it_sd": [], "solved": solved_fraction(runs, grid)}
    for i in range(len(grid)):
        costs = [g[i][0] for g in gridded if math.isfinite(g[i][0])]
        m, s = mean_std(costs)
        out["cost"].append(m)
        out["cost_sd"].append(s)
        out["all_solved"].append(bool(gridded) and len(costs) == len(gridded))
        out["some_solved"].append(0 < len(costs) < len(gridded))
        for key, j in (("rew", 1), ("it", 2)):
            m, s = mean_std([g[i][j] for g in gridded])
            out[key].append(m)
            out[key + "_sd"].append(s)
    return out


def error_bar_indices(grid, log, count=12):
    """About `count` indices of `grid` evenly spaced in time (log time when `log`)."""
    if len(grid) <= count:
        return list(range(len(grid)))
    pos = [math.log(t) for t in grid] if log else list(grid)
    out = []
    for c in range(count):
        target = pos[0] + (pos[-1] - pos[0]) * (c + 0.5) / count
        out.append(min(range(len(pos)), key=lambda i: abs(pos[i] - target)))
    return sorted(set(out))


def draw(ax, grid, mean, sd, colour, label, log, mask=None, dashed_mask=None):
    if dashed_mask is not None:
        ys = [m if d else math.nan for m, d in zip(mean, dashed_mask)]
        ax.plot(grid, ys, color=colour, linestyle="--", linewidth=1)
    ys = [m if mask is None or mask[i] else math.nan for i, m in enumerate(mean)]
    ax.plot(grid, ys, color=colour, label=label, linewidth=1.5)
    idx = [i for i in error_bar_indices(grid, log) if not math.isnan(ys[i])]
    ax.errorbar([grid[i] for i in idx], [ys[i] for i in idx], yerr=[sd[i] for i in idx],
                color=colour, fmt="none", capsize=2, linewidth=0.8)


def log_panels(log_time, grid):
    """Which of the four panels have a log time axis: "cost" (the default) the cost and solved
    panels, when the curves span at least a decade of time; "all" every panel; "none" none."""
    spans = grid[-1] / grid[0] >= 10
    if log_time == "all":
        return [True] * 4
    if log_time == "none":
        return [False] * 4
    return [spans, False, False, spans]


def caption(name, stat, n_min):
    if stat == "median":
        text = (f"{name}: median over trials; band: 95 % confidence interval of the median\n"
                "(order statistics, binomial; unsolved runs count as +inf cost, as in report.md;\n"
                "dotted: before the first progress sample, each trial's first-solution cost)")
        if n_min < 6:
            text += "\nno band: fewer than 6 trials give no 95 % interval"
        return text
    return (f"{name}: mean $\\pm$ 1 std over trials\n"
            "(dashed: mean over solved trials while some are unsolved)")


def plot_experiment(conn, exp, output, stat="median", log_time="cost"):
    eid, name, env, limit, period = exp
    data = planner_runs(conn, eid)
    grid = time_grid(data, limit, period)
    logs = log_panels(log_time, grid)
    fig, axes = plt.subplots(4, 1, figsize=(7, 10.5), gridspec_kw={"height_ratios": [3, 2, 2, 2]})
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    bands = []
    drawn = []
    for idx, (pname, runs) in enumerate(data):
        c = colours[idx % len(colours)]
        label = f"{pname} ({len(runs)} trials)"
        if stat == "median":
            s = median_series(runs, grid)
            drawn.append((label, c, s))
            draw_median(axes[0], grid, s, "cost", c, label, bands, sampled_from=period)
            draw_median(axes[1], grid, s, "rew", c, pname, bands)
            draw_median(axes[2], grid, s, "it", c, pname, bands)
        else:
            s = series(runs, grid)
            drawn.append((label, c, s))
            draw(axes[0], grid, s["cost"], s["cost_sd"], c, label, logs[0],
                 mask=s["all_solved"], dashed_mask=s["some_solved"])
            draw(axes[1], grid, s["rew"], s["rew_sd"], c, pname, logs[1])
            draw(axes[2], grid, s["it"], s["it_sd"], c, pname, logs[2])
        axes[3].step(grid, s["solved"], where="post", color=c, label=pname)
    for ax, log in zip(axes, logs):
        if log:
            ax.set_xscale("log")
        ax.set_xlim(grid[0], grid[-1])
    fill_bands(bands)
    for ax, label in zip(axes, ("best solution cost [objective units]", "rewirings [count]",
                                "iterations [count]", "trials solved [fraction]")):
        ax.set_ylabel(label, fontsize=9)
    axes[3].set_ylim(-0.03, 1.03)
    for ax in axes:
        log = ax.get_xscale() == "log"
        ax.set_xlabel("planning time [s]" + (", log scale" if log else ""), fontsize=8)
        ax.grid(True, alpha=0.3, which="both" if log else "major")
    n_min = min((len(runs) for _, runs in data), default=0)
    fig.suptitle(caption(name, stat, n_min), fontsize=9)
    handles, labels = axes[0].get_legend_handles_labels()
    # The legend sits between the title and the panels: it never hides a curve.
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.935),
               ncol=min(3, max(1, len(labels))), fontsize=8, frameon=False)
    rows = (len(labels) + 2) // 3
    fig.tight_layout()
    fig.subplots_adjust(top=0.915 - 0.02 * rows)
    base = os.path.join(output, safe_path_component(name))
    files = []
    for ext in ("png", "svg"):
        fig.savefig(inside(output, f"{base}.{ext}"), dpi=120)
        files.append(f"{base}.{ext}")
    plt.close(fig)
    return files + plot_paper(output, base, stat, grid, logs[0], period, drawn)


def plot_paper(output, base, stat, grid, log, period, drawn):
    """BASE_paper.{png,svg}: the cost and solved panels alone, one column wide (3.5 in), with
    a shared time axis and the legend below them; returns the paths."""
    fig, axes = plt.subplots(2, 1, figsize=(3.5, 4.6), sharex=True,
                             gridspec_kw={"height_ratios": [3, 2]})
    bands = []
    for label, c, s in drawn:
        if stat == "median":
            draw_median(axes[0], grid, s, "cost", c, label, bands, sampled_from=period)
        else:
            draw(axes[0], grid, s["cost"], s["cost_sd"], c, label, log, mask=s["all_solved"],
                 dashed_mask=s["some_solved"])
        axes[1].step(grid, s["solved"], where="post", color=c)
    if log:
        axes[1].set_xscale("log")
    axes[1].set_xlim(grid[0], grid[-1])
    fill_bands(bands)
    axes[0].set_ylabel("best solution cost [objective units]", fontsize=8)
    axes[1].set_ylabel("trials solved [fraction]", fontsize=8)
    axes[1].set_ylim(-0.03, 1.03)
    axes[1].set_xlabel("planning time [s]" + (", log scale" if log else ""), fontsize=8)
    for ax in axes:
        ax.tick_params(labelsize=7)
        ax.grid(True, alpha=0.3, which="both" if log else "major")
    what = ("median over trials (dotted: first solutions only)\nband: 95 % CI of the median"
            if stat == "median"
            else "mean $\\pm$ 1 std (dashed: solved trials only)")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=1, fontsize=7, frameon=False,
               title=what, title_fontsize=7)
    fig.tight_layout()
    fig.subplots_adjust(bottom=0.15 + 0.035 * len(labels), hspace=0.08)
    files = []
    for ext in ("png", "svg"):
        fig.savefig(inside(output, f"{base}_paper.{ext}"), dpi=200)
        files.append(f"{base}_paper.{ext}")
    plt.close(fig)
    return files


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("database")
    parser.add_argument("--output", required=True)
    parser.add_argument("--experiment", default="")
    parser.add_argument("--list", default="", help="write the paths of the figures here")
    parser.add_argument("--stat", choices=("median", "mean"), default="median",
                        help="median with bands of its 95 %% confidence interval, or mean +- 1 std")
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
