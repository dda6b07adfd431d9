# The LES paper's arm experiments (Joshi, Hutchinson & Tsiotras, Section "Numerical experiments")
# with each arm twice: as the paper states it, Bullet on the project's link volumes
# (panda-shelf, baxter-pillar), and as spheres with the SIMD `spheres` backend
# (panda-shelf-spheres: 67 spheres, start moved 0.20 rad to be valid for them;
# baxter-pillar-spheres: 79 spheres). Informed, Relevant Region and LES, all with RRT#; goal bias
# 5 %; p_LES = p_rel = 0.5; delta = 1e-4; 100 trials.
#
#   lesplan bench experiments/arms-spheres.yaml -o results/arms-spheres
#
# The sphere models are conservative (every point of the original volumes lies inside them), so
# their optimal costs are at least those of the original volumes; the two rows of an arm differ
# in the collision model as well as in speed. Budgets are those of les-paper.yaml. Total
# planning time: 3 pipelines x 100 trials x 360 s = 108 000 s, about 15 h on two cores; run one
# environment with `--environment NAME`.
name: arms-spheres
time: 60.0
trials: 100
seed: 1
goal_bias: 0.05
period: 0.05
environments:
  - {name: panda-shelf, time: 60.0}
  - {name: panda-shelf-spheres, time: 60.0}
  - {name: baxter-pillar, time: 120.0}
  - {name: baxter-pillar-spheres, time: 120.0}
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
