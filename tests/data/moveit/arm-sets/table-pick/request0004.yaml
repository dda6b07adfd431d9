# table-pick problem 0004 of `lesplan generate-problems --scenario table-pick --count 4 --seed 1`
# (problem seed 8709371129873690709, scene draw 1).
# Goal region of panda_hand: box [-0.28975, -0.366, 0.2635] .. [0.28975, 0.366, 0.4035] in the frame at [0.5609900795, 0.2246522217, 0] turned 0.3809 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.610896, -0.12938, -0.229806, -2.288952, 1.82366, 1.981172, -2.695187]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 1.658081, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: -0.677509, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -0.930335, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.700565, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: -1.179801, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.083578, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: 1.548061, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
