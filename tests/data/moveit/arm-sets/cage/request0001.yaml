# cage problem 0001 of `lesplan generate-problems --scenario cage --count 4 --seed 1`
# (problem seed 11400714819323198484, scene draw 1).
# Goal region of panda_hand: box [-0.52965, -0.52965, 0.05] .. [0.52965, 0.52965, 0.91645] in the frame at [0, 0, 0] turned 0.2596 rad about z
# Start region of panda_hand: box [-0.52965, -0.52965, 0.05] .. [0.52965, 0.52965, 0.91645] in the frame at [0, 0, 0] turned 0.2596 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.065593, 0.150715, -2.466533, -2.581067, -0.685878, 0.770736, 2.123476]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 1.217706, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: -0.383169, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -2.146506, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.3885, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: -1.356742, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 0.778848, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: -0.172175, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
