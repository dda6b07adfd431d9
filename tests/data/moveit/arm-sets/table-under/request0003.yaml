# table-under problem 0003 of `lesplan generate-problems --scenario table-under --count 4 --seed 1`
# (problem seed 15755400384260043838, scene draw 1).
# Goal region of panda_hand: box [-0.2247, -0.4667, 0.05] .. [0.2247, 0.4667, 0.3673] in the frame at [0.5011953292, -0.265981206, 0] turned -0.4879 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.475782, -1.1934, 1.077039, -0.212851, 2.285354, 1.359523, 1.258289]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 1.654399, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: -1.681956, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -1.550237, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -0.964446, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: -1.297519, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 2.253582, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: -0.364134, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
