# How close the first second gets to a minute on the generated arm problem sets
# (docs/moveit.md, "Generated arm problem sets"; problems/ at the top of the source tree): RRT#
# with Connect and the `spheres` backend, Informed and LES, each without refinement and with the
# arm refinement `reduce+partial-shortcut` (partial-shortcut: 1000 attempts, a random number of joints per
# attempt; refine_share 0.3), 60 s, one trial on each of the first 4 problems of each scenario;
# the progress table holds each run's cost at 1 s.
#
#   lesplan bench experiments/arm-sets-convergence.yaml -o results/arm-sets-convergence
#
# 4 pipelines x 20 problems x 60 s = 4800 s, about 40 min on two cores.
name: arm-sets-convergence
time: 60.0
trials: 1
seed: 1
goal_bias: 0.05
period: 0.05
environments:
  - {name: shelf, problem_set: ../problems/shelf, moveit: ../tests/data/moveit/panda.yaml,
     max_problems: 4}
  - {name: cage, problem_set: ../problems/cage, moveit: ../tests/data/moveit/panda.yaml,
     max_problems: 4}
  - {name: box, problem_set: ../problems/box, moveit: ../tests/data/moveit/panda.yaml,
     max_problems: 4}
  - {name: table-pick, problem_set: ../problems/table-pick, moveit: ../tests/data/moveit/panda.yaml,
     max_problems: 4}
  - {name: table-under, problem_set: ../problems/table-under,
     moveit: ../tests/data/moveit/panda.yaml, max_problems: 4}
pipelines:
  - {name: informed-connect, sampler: informed, growth: connect, processing: rrt-sharp,
     collision: spheres}
  - name: les-connect
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    growth: connect
    processing: rrt-sharp
    collision: spheres
  - name: informed-connect-refined
    sampler: informed
    growth: connect
    processing: rrt-sharp
    collision: spheres
    refinement:
      name: reduce+partial-shortcut
      params: {partial-shortcut.attempts: 1000, partial-shortcut.joints: 0}
    refine_share: 0.3
  - name: les-connect-refined
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    growth: connect
    processing: rrt-sharp
    collision: spheres
    refinement:
      name: reduce+partial-shortcut
      params: {partial-shortcut.attempts: 1000, partial-shortcut.joints: 0}
    refine_share: 0.3
