# table-under problem 0002 of `lesplan generate-problems --scenario table-under --count 4 --seed 1`
# (problem seed 4354685564936845355, scene draw 1).
# Goal region of panda_hand: box [-0.24525, -0.3796, 0.05] .. [0.24525, 0.3796, 0.4089] in the frame at [0.651661706, 0.01342613037, 0] turned 0.0206 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.432884, 1.016458, 1.11691, -2.310626, 0.922566, 1.582897, 1.969763]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: -0.199025, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 1.614251, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -1.0653, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -0.708138, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 1.714012, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.04423, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: -0.096775, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
