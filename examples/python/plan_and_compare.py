#!/usr/bin/python3
"""Plans on the 2-D potential cost-map with LES, draws the tree and the best path, and compares
two samplers (Informed and LES, both with RRT#) over a few paired seeds.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/plan_and_compare.py --out out/py
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import lesplan  # noqa: E402


def plan_and_plot(iterations, out):
    env = lesplan.Environment("potential-2d")
    planner = lesplan.Planner(env, sampler="les", processing="rrt-sharp", seed=1)
    stats = planner.run(iterations=iterations)
    print(f"les: best cost {stats.best_cost:.4f} after {stats.iterations} iterations")
    tree = planner.tree()
    path = planner.path()
    fig, ax = plt.subplots(figsize=(6, 6))
    has_parent = tree.parents >= 0
    for child, parent in zip(tree.ids[has_parent], tree.parents[has_parent]):
        ax.plot(*tree.states[[parent, child]].T, color="0.6", linewidth=0.4)
    ax.plot(path[:, 0], path[:, 1], color="red", linewidth=2, label="best path")
    ax.set_xlim(env.lower[0], env.upper[0])
    ax.set_ylim(env.lower[1], env.upper[1])
    ax.set_aspect("equal")
    ax.legend(loc="upper left")
    fig.savefig(os.path.join(out, "tree.png"), dpi=100)
    plt.close(fig)
    del tree  # its states are a view of the planner's memory
    return planner


def compare(iterations, seeds):
    env = lesplan.Environment("potential-2d")
    costs = {}
    for name in ("informed", "les"):
        costs[name] = [lesplan.Planner(env, sampler=name, seed=s).run(iterations=iterations)
                       .best_cost for s in seeds]
    for name, c in costs.items():
        print(f"{name:>8}: median best cost {np.median(c):.4f} over seeds {list(seeds)}")
    return costs


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/python-example")
    parser.add_argument("--iterations", type=int, default=3000)
    parser.add_argument("--seeds", type=int, default=4)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    plan_and_plot(args.iterations, args.out)
    compare(args.iterations, range(1, args.seeds + 1))
    print("wrote " + os.path.join(args.out, "tree.png"))


if __name__ == "__main__":
    main()
