# Candidate 2: written by tests/data/moveit/make_fixtures.py.
name: bookcase_0002
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    header: {frame_id: panda_link0}
    transform: {translation: [0, 0, 0], rotation: [0, 0, 0, 1]}
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger]
  entry_values:
    - [false, true]
    - [true, false]
world:
  collision_objects:
    - id: bookcase
      header: {frame_id: world}
      pose: {position: [0.680714518343, 0.0103906176173, 0], orientation: [0, 0, 0.0154816082125, 0.999880152722]}
      primitives:
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 0.02, 1.4]}
        - {type: box, dimensions: [0.6, 0.02, 1.4]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.223789306176}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.559412345623}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.980340126262}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 1.35906705375}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.55, z: 0.7}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.55, z: 0.7}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      operation: 0
