# Candidate 1: written by tests/data/moveit/make_fixtures.py.
name: bookcase_0001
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
      pose: {position: [0.677142773211, 0.00478179088644, 0], orientation: [0, 0, -0.0157663295426, 0.999875703702]}
      primitives:
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 1.1, 0.02]}
        - {type: box, dimensions: [0.6, 0.02, 1.4]}
        - {type: box, dimensions: [0.6, 0.02, 1.4]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.227726317521}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.59656500701}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 1.00078412731}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 1.40873848288}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.55, z: 0.7}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.55, z: 0.7}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      operation: 0
