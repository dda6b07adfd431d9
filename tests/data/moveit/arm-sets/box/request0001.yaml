# box problem 0001 of `lesplan generate-problems --scenario box --count 4 --seed 1`
# (problem seed 11400714819323198484, scene draw 2).
# Goal region of panda_hand: box [-0.11615, -0.1426, 0.03] .. [0.11615, 0.1426, 0.2067] in the frame at [0.5526815069, -0.3273468679, 0.1869] turned -0.7382 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.262775, -1.458368, 1.653915, -0.834281, 1.388068, 1.613603, 0.363389]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 2.87191, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: -0.603495, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: 2.766935, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -1.405994, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 0.247522, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.690267, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: -0.09283, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
