# shelf problem 0003 of `lesplan generate-problems --scenario shelf --count 4 --seed 1`
# (problem seed 15755400384260043838, scene draw 1).
# Goal region of panda_hand: box [0.05, -0.38755, 0.3106] .. [0.243525, 0.38755, 0.4527] in the frame at [0.408976802, -0.2170414141, 0] turned -0.4879 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.621177, 1.390474, -0.780775, -0.91892, -0.273516, 1.725429, -0.658753]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: -1.465667, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 0.424583, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: 1.076715, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.214937, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 2.38818, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.498389, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: -2.857009, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
