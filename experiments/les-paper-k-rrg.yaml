# The LES paper's protocol on the three potential cost-maps (les-paper.yaml: Informed, Relevant
# Region and LES, all with RRT#; goal bias 5 %; p_LES = p_rel = 0.5; delta = 1e-4; the same
# budgets), with extend's near set changed from the paper's radius rule to the k nearest,
# k(n) = ceil(1.1 2^(d+1) e (1 + 1/d) log n) (Karaman & Frazzoli 2011; OMPL 1.5.2's default
# constant). It is the rule that ended lowest on the maps in near-rules.yaml (see RESULTS.md,
# "Near-set rules"). 30 trials per sampler.
#
#   lesplan bench experiments/les-paper-k-rrg.yaml -o results/les-paper-k-rrg
#
# Total planning time: 3 pipelines x 30 trials x (5 + 10 + 30) s = 4 050 s, about 34 min on two
# cores. In 6-D this rule joins a new vertex to nearly every other one (k(n) exceeds n while n is
# below a few thousand), so it runs about 580 iterations per second there.
name: les-paper-k-rrg
time: 30.0
trials: 30
seed: 1
goal_bias: 0.05
period: 0.05
environments:
  - {name: potential-2d, time: 5.0}
  - {name: potential-4d, time: 10.0}
  - {name: potential-6d, time: 30.0}
pipelines:
  - name: informed-k-rrg
    sampler: informed
    growth: {name: extend, params: {near: k, k_constant: rrg}}
    processing: rrt-sharp
  - name: relevant-region-k-rrg
    sampler: {name: relevant-region, params: {p_rel: 0.5, epsilon_factor: 1.5}}  # eps = 1.5 eta
    growth: {name: extend, params: {near: k, k_constant: rrg}}
    processing: rrt-sharp
  - name: les-k-rrg
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    growth: {name: extend, params: {near: k, k_constant: rrg}}
    processing: rrt-sharp
