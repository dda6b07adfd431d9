# A table scene for lesplan's Panda in MoveIt's compact YAML form: points and quaternions as
# lists ([x, y, z], [x, y, z, w]), primitive types and operations as names, a frame given by
# fixed_frame_transforms, a cone, an inline mesh, an APPEND and a REMOVE. Authored for lesplan's
# tests.
name: table_0002
robot_model_name: panda
robot_state:
  joint_state: {name: [panda_joint1, panda_joint2], position: [0.5, -0.5]}
fixed_frame_transforms:
  - {child_frame_id: table, header: {frame_id: world}, transform: {translation: [0.6, 0, 0.2], rotation: [0, 0, 0.7071067811865476, 0.7071067811865476]}}
allowed_collision_matrix:
  entry_names: [panda_link6, panda_link8]
  entry_values:
    - enabled: [false, true]
    - enabled: [true, false]
world:
  collision_objects:
    - id: table_top
      header: {frame_id: table}
      primitives:
        - {type: box, dimensions: [0.8, 0.6, 0.04]}
      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]
      operation: add
    - id: scratch
      header: {frame_id: panda_link0}
      primitives: [{type: sphere, dimensions: [0.1]}]
      primitive_poses: [{position: [0, 0, 2], orientation: [0, 0, 0, 1]}]
    - id: cone
      header: {frame_id: panda_link0}
      primitives: [{type: cone, dimensions: [0.2, 0.05]}]
      primitive_poses: [{position: [0.5, 0.2, 0.4], orientation: [1, 0, 0, 0]}]
    - id: table_top
      header: {frame_id: table}
      primitives: [{type: cylinder, dimensions: [0.3, 0.02]}]
      primitive_poses: [{position: [0.3, 0.2, 0.17], orientation: [0, 0, 0, 1]}]
      operation: append
    - id: wedge
      header: {frame_id: table}
      pose: {position: [0, 0, 0.1], orientation: [0, 0, 0, 1]}
      meshes:
        - vertices: [[0, 0, 0], [0.1, 0, 0], {x: 0, y: 0.1, z: 0}, [0, 0, 0.1], [0.1, 0, 0], [5, 5, 5]]
          triangles:
            - {vertex_indices: [0, 1, 2]}
            - {vertex_indices: [0, 1, 3]}
            - [0, 2, 3]
            - {vertex_indices: [4, 2, 3]}
      mesh_poses: [{position: [0.05, 0, 0], orientation: [0, 0, 0, 1]}]
    - id: scratch
      operation: remove
