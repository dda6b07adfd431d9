# Written by tests/data/moveit/make_fixtures.py.
name: equivalence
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
      pose: {position: [0.62, 0.05, 0], orientation: [0, 0, 0.0599640064794, 0.998200539935]}
      primitives:
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 0.02, 1.4]}
        - {type: box, dimensions: [0.6, 0.02, 1.4]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.2}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.6}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 1}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 1.4}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.55, z: 0.7}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.55, z: 0.7}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      operation: 0
    - id: loose
      header: {frame_id: world}
      primitives:
        - {type: box, dimensions: [0.1, 0.2, 0.15]}
        - {type: cylinder, dimensions: [0.4, 0.05]}
        - {type: sphere, dimensions: [0.08]}
      primitive_poses:
        - position: {x: -0.35, y: 0.3, z: 0.4}
          orientation: {x: 0.168490940966, y: -0.0588567839782, z: 0.257858895284, w: 0.949555407501}
        - position: {x: -0.2, y: -0.45, z: 0.5}
          orientation: {x: 0.553387216604, y: 0.163968874295, z: -0.112177142328, w: 0.808883851675}
        - position: {x: 0.1, y: 0.5, z: 0.9}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      operation: 0
