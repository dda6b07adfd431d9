# Time to the first solution on the generated arm problem sets (docs/moveit.md, "Generated arm
# problem sets": 5 scenarios x 100 problems, seed 1, in problems/ at the top of the source tree),
# with the `spheres` backend (spheres generated from the Panda's link volumes): RRT# + Informed with
# Extend against Connect (bidirectional, Kuffner & LaValle 2000), 1 s, one trial per problem.
#
#   lesplan bench experiments/arm-sets-first-solution.yaml -o results/arm-sets-first-solution
#
# 2 pipelines x 500 problems x 1 s = 1000 s, about 8.5 min on two cores.
name: arm-sets-first-solution
time: 1.0
trials: 1
seed: 1
goal_bias: 0.05
period: 0.001
environments:
  - {name: shelf, problem_set: ../problems/shelf, moveit: ../tests/data/moveit/panda.yaml}
  - {name: cage, problem_set: ../problems/cage, moveit: ../tests/data/moveit/panda.yaml}
  - {name: box, problem_set: ../problems/box, moveit: ../tests/data/moveit/panda.yaml}
  - {name: table-pick, problem_set: ../problems/table-pick, moveit: ../tests/data/moveit/panda.yaml}
  - {name: table-under, problem_set: ../problems/table-under,
     moveit: ../tests/data/moveit/panda.yaml}
pipelines:
  - {name: informed-extend, sampler: informed, growth: extend, processing: rrt-sharp,
     collision: spheres}
  - {name: informed-connect, sampler: informed, growth: connect, processing: rrt-sharp,
     collision: spheres}
