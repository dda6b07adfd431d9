# Refinement on the potential cost-maps: LES with RRT# and the k-nearest near rule
# (`near: k`), without refinement, with `relax` (gradient descent on the waypoints under the
# exact edge cost) and with `shortcut+relax`, each with the default refine_share 0.1.
# 10 trials of 5 s. Optimum of potential-2d within its bounds: 17.799
# (tests/samplers/reference_cost_test.cpp).
#
#   lesplan bench experiments/refinement-maps.yaml -o results/refinement-maps
#
# 2 environments x 3 pipelines x 10 trials x 5 s = 300 s, about 2.5 min on two cores.
name: refinement-maps
time: 5.0
trials: 10
seed: 1
goal_bias: 0.05
period: 0.05
environments:
  - potential-2d
  - potential-6d
pipelines:
  - name: les
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    growth: {name: extend, params: {near: k}}
    processing: rrt-sharp
  - name: les-relax
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    growth: {name: extend, params: {near: k}}
    processing: rrt-sharp
    refinement: relax
  - name: les-shortcut-relax
    sampler: {name: les, params: {p_les: 0.5, delta: 1.0e-4}}
    growth: {name: extend, params: {near: k}}
    processing: rrt-sharp
    refinement: shortcut+relax
