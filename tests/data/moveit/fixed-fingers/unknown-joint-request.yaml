# Request 0001 of the fixed-finger problem set with a joint arm.urdf does not have
# (panda_joint9) in its start state (lesplan's tests: an error naming the joint and the file).
group_name: panda_arm
allowed_planning_time: 1
num_planning_attempts: 1
start_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_finger_joint1, panda_finger_joint2, panda_joint9]
    position: [1.5, 0.0, 0.035, 0.035, 0.1]
    velocity: []
    effort: []
  multi_dof_joint_state: {joint_names: [], transforms: [], twist: [], wrench: []}
  attached_collision_objects: []
  is_diff: false
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: -1.5, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 0.0, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
