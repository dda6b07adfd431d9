# Iterations to the first path on the Panda shelf problem with Bullet: lesplan's RRT# (informed;
# the three samplers sample uniformly until the first path, so one stands for all) against OMPL
# 1.5.2's RRT* with the radius rule of lesplan's default extend (use_k_nearest = 0, rewire factor
# 1.1), the same state space, goal, range eta, goal bias 5 % and motion resolution. What it
# measures is when the first path comes (a trial without one in 5 s counts as unsolved); the cost
# afterwards is not the point.
# 2 pipelines x 20 trials x 5 s = 200 s of planning (OMPL trials run one at a time).
#
#   cmake -DLESPLAN_WITH_OMPL=ON ...   # the OMPL backend is optional
#   lesplan bench experiments/first-path-panda.yaml --jobs 2 -o results/first-path-panda
name: first-path-panda
time: 5.0
trials: 20
seed: 1
goal_bias: 0.05
period: 0.05
environments:
  - {name: panda-shelf, time: 5.0}
pipelines:
  - name: informed
    sampler: informed
    processing: rrt-sharp
  - name: ompl:RRTstar-radius
    planner: RRTstar
    params: {use_k_nearest: false, rewire_factor: 1.1}
