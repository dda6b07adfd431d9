# The motion-plan request of scene0002.yaml in compact form: tolerances left out (the reader's
# default applies) and empty path constraints. Authored for lesplan's tests.
group_name: panda_arm
start_state: {joint_state: {name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7], position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}}
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: -1.0}
      - {joint_name: panda_joint2, position: 0.2, tolerance_above: 0.01}
      - {joint_name: panda_joint3, position: 0.3}
      - {joint_name: panda_joint4, position: -2.0}
      - {joint_name: panda_joint5, position: 0.5}
      - {joint_name: panda_joint6, position: 1.5}
      - {joint_name: panda_joint7, position: 0.7}
path_constraints: {joint_constraints: [], position_constraints: []}
workspace_parameters: {min_corner: [-1, -1, -1], max_corner: [1, 1, 1]}
