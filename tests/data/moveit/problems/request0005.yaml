# request0005: written by tests/data/moveit/make_fixtures.py.
group_name: panda_arm
allowed_planning_time: 10
num_planning_attempts: 1
planner_id: RRTConnect
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.794, -1.761, -2.144, -1.568, -0.805, 2.537, 0.808]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 1.817, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 1.762, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -1.196, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -1.676, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 1.639, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.871, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: 0.926, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
workspace_parameters: {header: {frame_id: world}, min_corner: [-1, -1, -1], max_corner: [1, 1, 1]}
