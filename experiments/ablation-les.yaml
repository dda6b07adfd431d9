# Ablation of the LES sampler on the 6-D potential cost-map (where LES helps in the paper), with
# RRT# and goal bias 5 %, against Informed as the baseline:
#   les-pk:   p_les in {0.25, 0.5, 0.75} x depth k in {1, 2, 3, exact}        (12 pipelines)
#   les-impl: children_subset in {contiguous, all} x gradient in {analytic, numeric}
#             at p_les = 0.5 and the default depth                            (4 pipelines)
# 17 pipelines x 30 trials x 30 s = 15 300 s of planning: about 2 h 10 min on two cores.
#
#   lesplan bench experiments/ablation-les.yaml -o results/ablation-les
#
# Pipelines are named e.g. "les-pk[p_les=0.25,depth=1]". Adding values to a sweep later and
# re-running only runs the new pipelines (finished ones are found in the database).
name: ablation-les
time: 30.0
trials: 30
seed: 1
goal_bias: 0.05
period: 0.05
environments:
  - potential-6d
pipelines:
  - name: informed
    sampler: informed
    processing: rrt-sharp
  - name: les-pk
    sampler: {name: les, params: {delta: 1.0e-4}}
    processing: rrt-sharp
    sweep:
      sampler.p_les: [0.25, 0.5, 0.75]
      sampler.depth: [1, 2, 3, exact]
  - name: les-impl
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    processing: rrt-sharp
    sweep:
      sampler.children_subset: [contiguous, all]
      sampler.gradient: [analytic, numeric]
