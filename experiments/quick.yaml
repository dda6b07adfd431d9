# Quick check of the LES paper's headline result on the 6-D potential cost-map: Informed vs
# Relevant Region vs LES, all with RRT#'s global rewiring, goal bias 5 %.
# 3 pipelines x 8 trials x 10 s = 240 s of planning: about two minutes on two cores.
#
#   lesplan bench experiments/quick.yaml -o results/quick
#
# writes results/quick.db and, with -o, the figures (results/quick/quick_potential-6d.{png,svg})
# and the report (results/quick/report.md, summary.csv, mann_whitney.csv).
name: quick
time: 10.0          # seconds of planning per trial
trials: 8
seed: 1             # trial i uses seed 1 + i in every pipeline (paired trials)
goal_bias: 0.05
period: 0.05        # progress sampled every 50 ms of planning time
environments:
  - potential-6d    # eta = the environment's default (the paper's 1.5)
pipelines:
  - name: informed
    sampler: informed
    processing: rrt-sharp
  - name: relevant-region
    sampler: {name: relevant-region, params: {p_rel: 0.5, epsilon_factor: 1.5}}  # eps = 1.5 eta
    processing: rrt-sharp
  - name: les
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    processing: rrt-sharp
