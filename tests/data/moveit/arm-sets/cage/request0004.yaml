# cage problem 0004 of `lesplan generate-problems --scenario cage --count 4 --seed 1`
# (problem seed 8709371129873690709, scene draw 1).
# Goal region of panda_hand: box [-0.5435, -0.5435, 0.05] .. [0.5435, 0.5435, 1.0844] in the frame at [0, 0, 0] turned 1.4099 rad about z
# Start region of panda_hand: box [-0.5435, -0.5435, 0.05] .. [0.5435, 0.5435, 1.0844] in the frame at [0, 0, 0] turned 1.4099 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.375391, -0.858423, 2.514951, -2.082967, -2.648191, 1.832893, -0.817405]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 1.639434, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: -0.249233, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: 1.007487, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.191994, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: -2.118509, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.981262, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: 0.738823, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
