# shelf problem 0004 of `lesplan generate-problems --scenario shelf --count 4 --seed 1`
# (problem seed 8709371129873690709, scene draw 1).
# Goal region of panda_hand: box [0.05, -0.312, 0.6646] .. [0.29235, 0.312, 0.7939] in the frame at [0.4556245756, 0.1824579023, 0] turned 0.3809 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.202107, 0.302623, 2.303878, -0.59146, 2.490455, 0.989034, -2.445772]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 1.82331, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 0.966584, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -2.000635, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -1.603548, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 1.536437, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 2.204239, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: -0.764933, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
