# cage problem 0002 of `lesplan generate-problems --scenario cage --count 4 --seed 1`
# (problem seed 4354685564936845355, scene draw 1).
# Goal region of panda_hand: box [-0.5903, -0.5903, 0.05] .. [0.5903, 0.5903, 0.9937] in the frame at [0, 0, 0] turned 0.7108 rad about z
# Start region of panda_hand: box [-0.5903, -0.5903, 0.05] .. [0.5903, 0.5903, 0.9937] in the frame at [0, 0, 0] turned 0.7108 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.976056, -1.529059, 2.047112, -2.69488, -1.011216, 1.059287, -1.507264]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: -2.869297, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: -1.522403, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: 0.419252, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.625105, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 1.486865, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.208794, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: 0.649042, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
