# The full protocol of the LES paper (Joshi, Hutchinson & Tsiotras, "LES: Locally Exploitative
# Sampling for Robot Path Planning", Section "Numerical experiments"): Informed, Relevant Region and LES samplers, all with RRT#'s
# global rewiring; goal bias 5 %; p_LES = p_rel = 0.5; delta = 1e-4; 100 trials per experiment;
# Figure 4 plots mean and standard deviation of best cost, rewirings and iterations vs time.
#
#   lesplan bench experiments/les-paper.yaml -o results/les-paper
#
# Time budgets (the paper gives none; these are chosen so that the mean-cost curves have
# flattened by the end of the budget — check the figures and raise a budget if a curve still falls):
#   potential-2d    5 s   (converges within ~1 s; LES shows no gain in 2-D)
#   potential-4d   10 s
#   potential-6d   30 s   (the paper's code uses w = 3 and eta 1.5-2; the environment's defaults)
#   panda-shelf    60 s   (7-DOF, path length, eta = 1.2)
#   baxter-pillar 120 s   (14-DOF, path length, eta = 2)
# Total planning time: 3 pipelines x 100 trials x 225 s = 67 500 s, i.e. about 9.4 h on two
# cores (`--jobs`, default all cores). Interrupt any time (Ctrl-C or kill): re-running the same
# command resumes with the missing trials. `--environment NAME` runs one environment only.
# The range eta of each environment is its registered default (the paper's values).
name: les-paper
time: 30.0
trials: 100
seed: 1
goal_bias: 0.05
period: 0.05
environments:
  - {name: potential-2d, time: 5.0}
  - {name: potential-4d, time: 10.0}
  - {name: potential-6d, time: 30.0}
  - {name: panda-shelf, time: 60.0}
  - {name: baxter-pillar, time: 120.0}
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
