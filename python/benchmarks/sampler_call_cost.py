#!/usr/bin/python3
"""Cost per call of a sampler written in Python against the same sampler in C++.

The example path-bias sampler as a C++ plugin (examples/sampler_plugin/path_bias_plugin.cpp) and as
its Python twin (python/tests/path_bias.py) draw the same random numbers, so two planners with the same
seed grow the same graph bit for bit (checked at the end of every repetition): the difference of
their iteration times is the difference of their sampler calls alone. Per repetition (seed), both
planners are grown to `--grow` iterations (not timed), then `--iterations` more of each are timed
in alternating chunks (the order flips every chunk) in this one process. Goal bias 0: every
iteration calls the sampler once.

    PYTHONPATH=build/release/python:python/tests /usr/bin/python3 \\
        python/benchmarks/sampler_call_cost.py build/release/tests/readme/libpath_bias.so
"""
import argparse
import statistics
import time

import numpy as np

import lesplan
from path_bias import PathBiasSampler


def timed(planner, iterations):
    t0 = time.perf_counter()
    planner.run(iterations=iterations)
    return time.perf_counter() - t0


def repetition(env, seed, grow, iterations, chunk):
    cpp = lesplan.Planner(env, sampler="path-bias", sampler_params={"sigma": 0.1},
                          goal_bias=0.0, seed=seed)
    py = lesplan.Planner(env, sampler=PathBiasSampler(sigma=0.1), goal_bias=0.0, seed=seed)
    cpp.run(iterations=grow)
    py.run(iterations=grow)
    t = {"cpp": 0.0, "py": 0.0}
    for k in range(iterations // chunk):
        order = [("cpp", cpp), ("py", py)] if k % 2 == 0 else [("py", py), ("cpp", cpp)]
        for name, planner in order:
            t[name] += timed(planner, chunk)
    for a, b in zip(cpp.tree(copy=True), py.tree(copy=True)):
        assert np.array_equal(a, b), "the two planners diverged"
    n = (iterations // chunk) * chunk
    s = cpp.stats
    return t["cpp"] / n, t["py"] / n, s.vertices, s.first_solution_iteration if s.solved else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("plugin", help="libpath_bias.so (built in build/release/tests/readme)")
    parser.add_argument("--env", action="append", default=None)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--grow", type=int, default=10000)
    parser.add_argument("--iterations", type=int, default=2000)
    parser.add_argument("--chunk", type=int, default=250)
    args = parser.parse_args()
    lesplan.load_plugin(args.plugin)
    print("| environment | seed | vertices | first solution (iteration) | C++ per iteration | "
          "Python per iteration | Python / C++ | Python - C++ per call |")
    print("|---|---|---|---|---|---|---|---|")
    for name in args.env or ["potential-2d", "potential-6d"]:
        env = lesplan.Environment(name)
        rows = [repetition(env, s, args.grow, args.iterations, args.chunk)
                for s in range(1, args.seeds + 1)]
        for seed, (c, p, n, first) in enumerate(rows, 1):
            print(f"| {name} | {seed} | {n} | {first} | {c * 1e6:.2f} us | {p * 1e6:.2f} us | "
                  f"{p / c:.2f} | {(p - c) * 1e6:.2f} us |")
        c = statistics.median(r[0] for r in rows)
        p = statistics.median(r[1] for r in rows)
        ratio = statistics.median(r[1] / r[0] for r in rows)
        diff = statistics.median(r[1] - r[0] for r in rows)
        print(f"| {name} | median | | | {c * 1e6:.2f} us | {p * 1e6:.2f} us | **{ratio:.2f}** | "
              f"**{diff * 1e6:.2f} us** |")


if __name__ == "__main__":
    main()
