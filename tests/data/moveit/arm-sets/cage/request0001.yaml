# cage problem 0001 of `lesplan generate-problems --scenario cage --count 4 --seed 1`
# (problem seed 11400714819323198484, scene draw 2).
# Goal region of panda_hand: box [-0.59695, -0.59695, 0.05] .. [0.59695, 0.59695, 1.03905] in the frame at [0, 0, 0] turned 0.8994 rad about z
# Start region of panda_hand: box [-0.59695, -0.59695, 0.05] .. [0.59695, 0.59695, 1.03905] in the frame at [0, 0, 0] turned 0.8994 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.586796, 1.426062, -1.983424, -2.080824, -1.690555, 1.696162, 1.372252]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 1.035158, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 0.475231, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: 2.584011, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -1.67131, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 2.714587, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.307508, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: 1.116711, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
