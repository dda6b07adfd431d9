# box problem 0002 of `lesplan generate-problems --scenario box --count 4 --seed 1`
# (problem seed 4354685564936845355, scene draw 3).
# Goal region of panda_hand: box [-0.0627, -0.1525, 0.03] .. [0.0627, 0.1525, 0.2497] in the frame at [0.6409837249, 0.1028213715, 0.1237] turned -0.3368 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.732172, 0.956585, 0.94577, -1.053315, -2.86953, 2.197157, 1.65233]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 0.912795, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 0.669601, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -0.995544, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -1.663935, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 1.24225, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.787775, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: -2.549487, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
