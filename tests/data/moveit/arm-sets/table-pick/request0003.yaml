# table-pick problem 0003 of `lesplan generate-problems --scenario table-pick --count 4 --seed 1`
# (problem seed 15755400384260043838, scene draw 1).
# Goal region of panda_hand: box [-0.2247, -0.4667, 0.1697] .. [0.2247, 0.4667, 0.3097] in the frame at [0.5011953292, -0.265981206, 0] turned -0.4879 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.952784, 0.359571, 1.079111, -0.980145, -0.780233, 1.717234, -2.535635]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 0.125315, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 0.296613, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -1.280399, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.299304, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 1.198775, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.385995, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: -2.714738, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
