# A bookshelf scene for lesplan's Panda in the form MotionBenchMaker writes (a
# moveit_msgs/PlanningScene dumped as YAML: keys in message order, points and quaternions as
# maps, primitive types as numbers). Authored for lesplan's tests.
name: bookshelf_0001
robot_state:
  joint_state:
    header:
      seq: 0
      stamp:
        secs: 0
        nsecs: 0
      frame_id: world
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.1, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.035, 0.035]
    velocity: []
    effort: []
  multi_dof_joint_state:
    header:
      seq: 0
      stamp:
        secs: 0
        nsecs: 0
      frame_id: world
    joint_names: [virtual_joint]
    transforms:
      - translation:
          x: 0
          y: 0
          z: 0
        rotation:
          x: 0
          y: 0
          z: 0
          w: 1
    twist: []
    wrench: []
  attached_collision_objects: []
  is_diff: false
robot_model_name: panda
fixed_frame_transforms:
  - header:
      seq: 0
      stamp:
        secs: 0
        nsecs: 0
      frame_id: panda_link0
    child_frame_id: world
    transform:
      translation:
        x: 0
        y: 0
        z: 0
      rotation:
        x: 0
        y: 0
        z: 0
        w: 1
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_rightfinger]
  entry_values:
    - [false, true, false, true]
    - [true, false, false, true]
    - [false, false, false, false]
    - [true, true, false, false]
  default_entry_names: []
  default_entry_values: []
link_padding: []
link_scale: []
object_colors: []
world:
  collision_objects:
    - header:
        seq: 0
        stamp:
          secs: 0
          nsecs: 0
        frame_id: world
      pose:
        position:
          x: 0.8
          y: 0.0
          z: 0.5
        orientation:
          x: 0
          y: 0
          z: 0.7071067811865476
          w: 0.7071067811865476
      id: shelf
      type:
        key: ""
        db: ""
      primitives:
        - type: 1
          dimensions: [1.2, 0.4, 0.04]
        - type: 1
          dimensions: [1.2, 0.4, 0.04]
      primitive_poses:
        - position:
            x: 0
            y: 0
            z: -0.3
          orientation:
            x: 0
            y: 0
            z: 0
            w: 1
        - position:
            x: 0
            y: 0.1
            z: 0.3
          orientation:
            x: 0.7071067811865476
            y: 0
            z: 0
            w: 0.7071067811865476
      meshes: []
      mesh_poses: []
      planes: []
      plane_poses: []
      subframe_names: []
      subframe_poses: []
      operation: 0
    - header:
        seq: 0
        stamp:
          secs: 0
          nsecs: 0
        frame_id: panda_link0
      id: pillar
      type:
        key: ""
        db: ""
      primitives:
        - type: 3
          dimensions: [0.6, 0.05]
      primitive_poses:
        - position:
            x: 0.4
            y: -0.4
            z: 0.3
          orientation:
            x: 0.7071067811865476
            y: 0
            z: 0
            w: 0.7071067811865476
      meshes: []
      mesh_poses: []
      planes: []
      plane_poses: []
      operation: 0
    - header:
        frame_id: world
      id: ball
      primitives:
        - type: 2
          dimensions: [0.05]
      primitive_poses:
        - position:
            x: 0.5
            y: 0.3
            z: 0.8
          orientation:
            x: 0
            y: 0
            z: 0
            w: 2
      operation: 0
  octomap:
    header:
      seq: 0
      stamp:
        secs: 0
        nsecs: 0
      frame_id: world
    origin:
      position:
        x: 0
        y: 0
        z: 0
      orientation:
        x: 0
        y: 0
        z: 0
        w: 1
    octomap:
      header:
        seq: 0
        stamp:
          secs: 0
          nsecs: 0
        frame_id: ""
      binary: false
      id: ""
      resolution: 0
      data: []
is_diff: false
