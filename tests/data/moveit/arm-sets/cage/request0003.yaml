# cage problem 0003 of `lesplan generate-problems --scenario cage --count 4 --seed 1`
# (problem seed 15755400384260043838, scene draw 1).
# Goal region of panda_hand: box [-0.50155, -0.50155, 0.05] .. [0.50155, 0.50155, 0.86215] in the frame at [0, 0, 0] turned 0.3882 rad about z
# Start region of panda_hand: box [-0.50155, -0.50155, 0.05] .. [0.50155, 0.50155, 0.86215] in the frame at [0, 0, 0] turned 0.3882 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.427531, 0.895983, 0.372238, -1.78529, -1.392784, 1.192081, 1.973316]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: -2.864823, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: -0.472868, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: 0.120551, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.450286, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 2.696988, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 0.946953, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: -0.239931, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
