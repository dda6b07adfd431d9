# table-under problem 0001 of `lesplan generate-problems --scenario table-under --count 4 --seed 1`
# (problem seed 11400714819323198484, scene draw 1).
# Goal region of panda_hand: box [-0.21655, -0.42095, 0.05] .. [0.21655, 0.42095, 0.3766] in the frame at [0.570098086, -0.1639341707, 0] turned -0.28 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.52146, 0.527065, -2.456503, -3.044456, -2.158317, 1.022437, 2.359053]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 2.845771, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: -1.739004, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: 1.805453, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -0.705419, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: -1.057172, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 0.964699, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: -1.580413, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
