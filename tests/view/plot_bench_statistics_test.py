#!/usr/bin/python3
"""plot_bench.py's statistics against oracles: its quantiles equal numpy's linear percentiles on
finite data and follow report.md's rule for runs without a solution (+inf, and a quantile that
would interpolate towards +inf is +inf); the median series of hand-made runs in closed form; the
file names of experiments (safe_path_component, as lesplan's safePathComponent).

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

# Three runs on the grid 0.1, 0.2, 0.3: samples (time, cost, rewirings, iterations).
runs = [
    [(0.1, None, 0, 10), (0.2, 4.0, 1, 20), (0.3, 3.0, 2, 30)],
    [(0.1, 5.0, 0, 12), (0.2, 5.0, 3, 22), (0.3, 2.0, 4, 32)],
    [(0.1, None, 0, 14), (0.2, None, 5, 24), (0.3, 1.0, 6, 34)],
]
s = plot_bench.median_series(runs, [0.1, 0.2, 0.3], 0.1)
check(f"solved fractions {s['solved']}", s["solved"] == [1 / 3, 2 / 3, 1.0])
check(f"cost medians {s['cost_med']}", s["cost_med"] == [inf, 5.0, 2.0])
check(f"cost Q1 {s['cost_q1']}", s["cost_q1"] == [inf, 4.5, 1.5])
check(f"iteration medians {s['it_med']}", s["it_med"] == [12, 22, 32])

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
