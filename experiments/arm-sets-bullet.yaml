# The generated arm problem sets (docs/moveit.md, "Generated arm problem sets"; problems/ at the top of
# the source tree) with Bullet on the Panda's link volumes: RRT# + Informed with Connect, 10 s,
# one trial on each of the first 20 problems of each scenario.
#
#   lesplan bench experiments/arm-sets-bullet.yaml -o results/arm-sets-bullet
#
# 100 problems x 10 s = 1000 s, about 8.5 min on two cores.
name: arm-sets-bullet
time: 10.0
trials: 1
seed: 1
goal_bias: 0.05
period: 0.01
environments:
  - {name: shelf, problem_set: ../problems/shelf, moveit: ../tests/data/moveit/panda.yaml,
     max_problems: 20}
  - {name: cage, problem_set: ../problems/cage, moveit: ../tests/data/moveit/panda.yaml,
     max_problems: 20}
  - {name: box, problem_set: ../problems/box, moveit: ../tests/data/moveit/panda.yaml,
     max_problems: 20}
  - {name: table-pick, problem_set: ../problems/table-pick, moveit: ../tests/data/moveit/panda.yaml,
     max_problems: 20}
  - {name: table-under, problem_set: ../problems/table-under,
     moveit: ../tests/data/moveit/panda.yaml, max_problems: 20}
pipelines:
  - {name: informed-connect, sampler: informed, growth: connect, processing: rrt-sharp,
     collision: bullet}
