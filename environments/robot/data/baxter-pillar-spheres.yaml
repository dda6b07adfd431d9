# baxter-pillar with the robot as spheres: baxter-spheres.urdf (written by `lesplan spherize`,
# see its first comment) in place of baxter.urdf; the same links, so the same allowed-collision
# matrix. For the `spheres` collision backend, which this file names as its default.
# LES paper, Baxter 14-DOF (both arms): path length in joint space around the pillar
# (the LES paper, Section "Numerical experiments"). Configuration order: left arm s0..w2, then right arm s0..w2.
type: robot
name: baxter-pillar-spheres
robot:
  urdf: baxter-spheres.urdf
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
# Checked (bullet, padding 0.04, resolution 0.05): the hypothesis that the published centre was
# in a world frame with the base on a 0.93 m pedestal (base-frame z = 1.1 - 0.93 = 0.17) does NOT
# make the problem non-trivial. At (0.5, 0, z), z = -0.1..1.1 in steps <= 0.1, start and goal are
# valid and the straight segment is valid too: along it both arms swing outwards (arm link
# origins stay at |y| >= 0.565 for x > 0.2), away from the pillar's padded slab |y| <= 0.44.
# Moving x (z 0.1..0.5): centre x <= 0.46 puts the start in collision (left upper elbow), x >= 0.47 leaves
# the segment free; moving y by 0.1 either way puts the start in collision. So no placement of
# this box between the arms blocks the straight segment with the published start and goal; the
# published placement is kept. (At z = 0.17 the 0.8 m pillar fills the gap between the arms'
# upper elbows at the start with about 3 cm to spare in x.) Planning, informed + rrt-sharp, 20 s,
# seeds 1/2/3: first solution 0.0009/0.0031/0.0037 s, best cost 5.074 (the straight line,
# target reached)/5.789/10.623; with z = 0.17: 0.0007/0.0022/0.0029 s, 5.074/5.789/5.570.
start: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
goal: [0.490, -0.166, -0.041, 1.56, 2.05, -0.085, 0.8264, -0.726, -1.54, 0.05, 1.72, 1.8, -1.22, -2.75]
eta: 2.0
collision: spheres
