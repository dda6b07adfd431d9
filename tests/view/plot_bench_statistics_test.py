#!/usr/bin/python3
"""plot_bench.py's statistics against oracles: its quantiles equal numpy's linear percentiles on
finite data and follow report.md's rule for runs without a solution (+inf, and a quantile that
would interpolate towards +inf is +inf); the ranks of the 95 % confidence interval of the median
against brute force (every one of the 2^n below/above patterns of n samples counted, n <= 18) and
against a binomial sum in floating point (larger n), and its coverage on seeded uniform samples;
the median series of hand-made runs in closed form (first solutions between progress samples, the
solved fraction); the file names of experiments (safe_path_component, as lesplan's
safePathComponent).

usage: plot_bench_statistics_test.py TOOLS_DIR
"""
import math
import random
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
import plot_bench  # noqa: E402

failures = []


def check(what, ok):
    if not ok:
        failures.append(what)


rng = random.Random(7)
for n in range(1, 40):
    xs = [rng.uniform(-5, 5) for _ in range(n)]
    for q in (0.0, 0.25, 0.5, 0.75, 1.0):
        got = plot_bench.quantile(xs, q)
        want = float(np.percentile(xs, 100 * q))
        check(f"quantile n={n} q={q}: {got} != {want}", abs(got - want) <= 1e-12)

inf = math.inf
check("Q1 of [1, 2, inf, inf]", plot_bench.quantile([2, inf, 1, inf], 0.25) == 1.75)
check("median of [1, 2, inf, inf] is inf", plot_bench.quantile([1, 2, inf, inf], 0.5) == inf)
check("median of [1, 2, 3, inf] is 2.5", plot_bench.quantile([1, 2, 3, inf], 0.5) == 2.5)
check("Q3 of [1, 2, 3, inf] is inf", plot_bench.quantile([1, 2, 3, inf], 0.75) == inf)
check("no values: NaN", math.isnan(plot_bench.quantile([], 0.5)))
check("NaN counters are left out", plot_bench.quartiles([math.nan, 1.0, 3.0])[1] == 2.0)



def brute_coverage(n, j, k):
    """P(j <= B < k), B ~ Binomial(n, 1/2), by counting the 2^n equally likely patterns."""
    hits = sum(1 for mask in range(2 ** n) if j <= bin(mask).count("1") < k)
    return hits / 2 ** n


def float_coverage(n, j, k):
    """The same probability summed in floating point from log-gamma."""
    return sum(math.exp(math.lgamma(n + 1) - math.lgamma(i + 1) - math.lgamma(n - i + 1)
                        - n * math.log(2)) for i in range(j, k))


for n in range(1, 19):
    ranks = plot_bench.median_interval_ranks(n)
    # The brute-force choice: the largest symmetric j whose coverage is >= 0.95.
    want = None
    for j in range(1, n // 2 + 1):
        if brute_coverage(n, j, n + 1 - j) >= 0.95:
            want = (j, n + 1 - j)
    check(f"n={n}: ranks {ranks}, brute force {want}", ranks == want)
check("no interval for n <= 5", all(plot_bench.median_interval_ranks(n) is None
                                    for n in range(0, 6)))
check("n = 6 is [X(1), X(6)]", plot_bench.median_interval_ranks(6) == (1, 6))
for n in (19, 20, 25, 30, 50, 51, 100, 101, 250, 1000):
    j, k = plot_bench.median_interval_ranks(n)
    check(f"n={n}: k = n + 1 - j", k == n + 1 - j)
    check(f"n={n}: coverage {float_coverage(n, j, k)} >= 0.95", float_coverage(n, j, k) >= 0.95)
    check(f"n={n}: a narrower interval covers less",
          float_coverage(n, j + 1, k - 1) < 0.95)
# Coverage on samples: the interval holds the median 0.5 of uniform samples in about the
# computed fraction of 4000 seeded draws (3.5 standard errors).
for n in (10, 30):
    j, k = plot_bench.median_interval_ranks(n)
    hits = 0
    draws = 4000
    for _ in range(draws):
        lo, _, hi = plot_bench.median_interval([rng.random() for _ in range(n)])
        hits += lo <= 0.5 < hi
    p = float_coverage(n, j, k)
    check(f"n={n}: empirical coverage {hits / draws} vs {p}",
          abs(hits / draws - p) < 3.5 * math.sqrt(p * (1 - p) / draws))
lo, med, hi = plot_bench.median_interval([1, 2, 3, 4, 5, 6, math.inf, math.inf])
check(f"interval of 8 with two unsolved: {(lo, med, hi)}", (lo, med, hi) == (1, 4.5, math.inf))
lo, med, hi = plot_bench.median_interval([3, 1, 2])
check("too few values: no interval", math.isnan(lo) and math.isnan(hi) and med == 2)


def run(first, samples):
    return {"first": first, "samples": samples}


# Three runs: samples (time, cost, rewirings, iterations); run 0 solves at 0.05 (cost 6), run 1
# at 0.15 (cost 5), run 2 never before 0.3.
runs = [
    run((0.05, 6.0), [(0.1, 4.0, 1, 20), (0.2, 4.0, 1, 20), (0.3, 3.0, 2, 30)]),
    run((0.15, 5.0), [(0.1, None, 0, 12), (0.2, 5.0, 3, 22), (0.3, 2.0, 4, 32)]),
    run(None, [(0.1, None, 0, 14), (0.2, None, 5, 24), (0.3, None, 6, 34)]),
]
grid = [0.01, 0.05, 0.1, 0.15, 0.2, 0.3]
s = plot_bench.median_series(runs, grid)
check(f"solved fractions {s['solved']}", s["solved"] == [0, 1 / 3, 1 / 3, 2 / 3, 2 / 3, 2 / 3])
check(f"cost medians {s['cost_med']}", s["cost_med"] == [inf, inf, inf, 5.0, 5.0, 3.0])
check(f"iteration medians {s['it_med']}", s["it_med"] == [0, 0, 14, 14, 22, 32])
check("run 0 at 0.05 costs 6", plot_bench.on_grid(runs[0], [0.05])[0][0] == 6.0)
check("before any sample the counters are 0", plot_bench.on_grid(runs[0], [0.01])[0][1:] == (0, 0))
g = plot_bench.time_grid([("p", runs)], 0.3, 0.1)
check(f"the grid starts before the first solution: {g[0]}", 0.03 < g[0] < 0.05)
check(f"the grid ends at the budget: {g[-1]}", g[-1] == 0.3)
check("the grid holds the checkpoints", all(any(abs(t - c) < 1e-12 for t in g)
                                             for c in (0.1, 0.2, 0.3)))

# File names: the same table as tests/tools/database_safety_test.cpp (safePathComponent).
for name, component in [("tiny/potential-2d", "tiny_potential-2d"),
                        ("ompl:RRTstar", "ompl:RRTstar"),
                        ("reduce+partial-shortcut", "reduce+partial-shortcut"),
                        ("../../x", "_._.__x~0e455557"), ("a_b", "a_b~e6c4a319"),
                        ("les[p_les=0.25]", "les[p_les=0.25]~9d8ddd33"),
                        (".hidden", "_hidden~28280da0"), ("\u00e9", "__~0ac21707")]:
    got = plot_bench.safe_path_component(name)
    check(f"safe_path_component({name!r}) = {got!r}, not {component!r}", got == component)

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("PASS")
