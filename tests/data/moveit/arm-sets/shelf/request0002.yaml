# shelf problem 0002 of `lesplan generate-problems --scenario shelf --count 4 --seed 1`
# (problem seed 4354685564936845355, scene draw 1).
# Goal region of panda_hand: box [0.05, -0.3222, 0.6193] .. [0.2589, 0.3222, 0.8181] in the frame at [0.5262883124, 0.01084307307, 0] turned 0.0206 rad about z
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.21338, 0.199972, 0.196583, -1.262728, 2.115553, 2.231672, 2.607432]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: -0.530153, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 0.480656, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: 1.20506, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -1.24123, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 0.200881, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.629546, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: -0.29399, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
