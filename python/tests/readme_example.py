# The Python examples of README.md and docs/python.md, line for line
# (readme.PythonExamplesMatchTheReadme); it runs in
# test_readme_example.py from a directory with experiments/ in it.
import lesplan
from path_bias import PathBiasSampler

print(sorted(lesplan.modules()["samplers"]))  # every module kind, with parameters
env = lesplan.Environment("potential-6d", width=3.0)
planner = lesplan.Planner(env, sampler="les", processing="rrt-sharp", growth="extend",
                          sampler_params={"p_les": 0.5}, seed=1)
stats = planner.run(seconds=2.0)  # or iterations=...; other threads run meanwhile
print(stats.best_cost, stats.iterations, stats.rewirings)
path = planner.path()  # (n, d) array, start to goal
tree = planner.tree()  # ids, parents, g, lmc, states (copies; copy=False: views, no copy)
times, costs = planner.trace.T  # each improvement of the best cost
result = lesplan.plan(env="potential-2d", sampler="les", time=0.5, seed=1)  # in one call
print(result.best_cost, result.path.shape, result.stats.iterations)

planner = lesplan.Planner(env, sampler=PathBiasSampler(sigma=0.2), seed=1)
planner.run(iterations=5000)

summary = lesplan.bench.run("experiments/quick.yaml", trials=2, db="results/quick.db")
runs, progress = lesplan.bench.load(summary.database)  # pandas DataFrames
print(runs.groupby("planner").best_cost.median())
