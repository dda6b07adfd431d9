# Generated arm problem sets: the project's Panda (MoveIt URDF + SRDF, group panda_arm, Bullet,
# resolution 0.01, eta 1.2: tests/data/moveit/panda.yaml) on five scenarios of
# `lesplan generate-problems`, 100 problems each, generated first from the top of the source
# tree (docs/moveit.md, "Problems as MoveIt writes them"):
#
#   for s in shelf cage box table-pick table-under; do
#     lesplan generate-problems --scenario $s --count 100 --seed 1 -o problems/$s; done
#   lesplan bench experiments/arm-sets.yaml -o results/arm-sets
#
# Protocol: every problem is one environment SET/NNNN with one trial (seed 1), 10 s each.
# Pipelines: the Informed, Relevant Region and LES samplers with RRT# processing (goal bias 5 %;
# p_rel = 0.5, epsilon = 1.5 eta; p_LES = 0.5, delta = 1e-4, as les-paper.yaml), each with the
# graph growth `extend` (one step of at most eta towards the sample) and `connect` (steps repeated
# towards the sample until it is reached or blocked, RRT-Connect's CONNECT: Kuffner & LaValle,
# ICRA 2000), each without and with the arm refinement `reduce+partial-shortcut` (1000 partial
# shortcuts of a random number of joints each, refine_share 0.3) applied to the solutions.
# Reported per set: solved within the budget, time to the first solution (median, 95th
# percentile, unsolved runs counted at the budget), median initial and final cost.
# Total planning time: 5 sets x 100 problems x 12 pipelines x 10 s = 60 000 s, about 8.3 h on
# two workers (-j 2); one set with `--environment NAME` is a fifth of that.
name: arm-sets
time: 10.0
trials: 1
seed: 1
goal_bias: 0.05
period: 0.05
environments:
  - {name: shelf, problem_set: ../problems/shelf, moveit: ../tests/data/moveit/panda.yaml}
  - {name: cage, problem_set: ../problems/cage, moveit: ../tests/data/moveit/panda.yaml}
  - {name: box, problem_set: ../problems/box, moveit: ../tests/data/moveit/panda.yaml}
  - {name: table-pick, problem_set: ../problems/table-pick, moveit: ../tests/data/moveit/panda.yaml}
  - {name: table-under, problem_set: ../problems/table-under,
     moveit: ../tests/data/moveit/panda.yaml}
pipelines:
  - {name: informed-extend, sampler: informed, growth: extend, processing: rrt-sharp}
  - {name: informed-connect, sampler: informed, growth: connect, processing: rrt-sharp}
  - name: informed-extend-refined
    sampler: informed
    growth: extend
    processing: rrt-sharp
    refinement:
      name: reduce+partial-shortcut
      params: {partial-shortcut.attempts: 1000, partial-shortcut.joints: 0}
    refine_share: 0.3
  - name: informed-connect-refined
    sampler: informed
    growth: connect
    processing: rrt-sharp
    refinement:
      name: reduce+partial-shortcut
      params: {partial-shortcut.attempts: 1000, partial-shortcut.joints: 0}
    refine_share: 0.3
  - name: relevant-region-extend
    sampler: {name: relevant-region, params: {p_rel: 0.5, epsilon_factor: 1.5}}
    growth: extend
    processing: rrt-sharp
  - name: relevant-region-connect
    sampler: {name: relevant-region, params: {p_rel: 0.5, epsilon_factor: 1.5}}
    growth: connect
    processing: rrt-sharp
  - name: relevant-region-extend-refined
    sampler: {name: relevant-region, params: {p_rel: 0.5, epsilon_factor: 1.5}}
    growth: extend
    processing: rrt-sharp
    refinement:
      name: reduce+partial-shortcut
      params: {partial-shortcut.attempts: 1000, partial-shortcut.joints: 0}
    refine_share: 0.3
  - name: relevant-region-connect-refined
    sampler: {name: relevant-region, params: {p_rel: 0.5, epsilon_factor: 1.5}}
    growth: connect
    processing: rrt-sharp
    refinement:
      name: reduce+partial-shortcut
      params: {partial-shortcut.attempts: 1000, partial-shortcut.joints: 0}
    refine_share: 0.3
  - name: les-extend
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    growth: extend
    processing: rrt-sharp
  - name: les-connect
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    growth: connect
    processing: rrt-sharp
  - name: les-extend-refined
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    growth: extend
    processing: rrt-sharp
    refinement:
      name: reduce+partial-shortcut
      params: {partial-shortcut.attempts: 1000, partial-shortcut.joints: 0}
    refine_share: 0.3
  - name: les-connect-refined
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    growth: connect
    processing: rrt-sharp
    refinement:
      name: reduce+partial-shortcut
      params: {partial-shortcut.attempts: 1000, partial-shortcut.joints: 0}
    refine_share: 0.3
