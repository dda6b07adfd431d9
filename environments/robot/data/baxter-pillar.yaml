# LES paper, Baxter 14-DOF (both arms): path length in joint space around the pillar
# (experiments.md). Configuration order: left arm s0..w2, then right arm s0..w2.
type: robot
name: baxter-pillar
robot:
  urdf: baxter.urdf
  joints: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2,
           right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
  allowed_collisions: baxter-acm.yaml
scene: pillar.yaml
padding: 0.04
resolution: 0.05        # the published code's validity resolution
# The published start (all zeros) and goal are within the limits and collision-free (bullet,
# padding 0.04): kept. Note: in the base frame as published, the pillar (z 0.85..1.35) lies
# above the arms' zero pose (z ~ 0.33); the straight joint-space segment start-goal is valid at
# resolution 0.05, so the pillar shapes the tree but not the straight-line optimum.
start: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
goal: [0.490, -0.166, -0.041, 1.56, 2.05, -0.085, 0.8264, -0.726, -1.54, 0.05, 1.72, 1.8, -1.22, -2.75]
eta: 2.0
collision: bullet
