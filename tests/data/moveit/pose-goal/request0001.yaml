# A pose goal for the Panda of ../scene0001.yaml (the bookshelf), as MoveIt's
# MoveGroupInterface::setPoseTarget writes it: a 2 cm box around the point 0.1 m along the hand's
# z axis (target_point_offset) and the hand pointing down within 0.05 rad per axis (rotation
# vector). The target is the hand at joint values (-1.2, 0.3, 0, -2.0, 0, 2.3, 0.785), left of
# the shelf. Authored for lesplan's tests.
workspace_parameters:
  header:
    seq: 0
    stamp:
      secs: 0
      nsecs: 0
    frame_id: world
  min_corner:
    x: -1
    y: -1
    z: -1
  max_corner:
    x: 1
    y: 1
    z: 1
start_state:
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
    joint_names: []
    transforms: []
    twist: []
    wrench: []
  attached_collision_objects: []
  is_diff: false
goal_constraints:
  - name: ""
    joint_constraints: []
    position_constraints:
      - header:
          seq: 0
          stamp:
            secs: 0
            nsecs: 0
          frame_id: world
        link_name: panda_hand
        target_point_offset:
          x: 0
          y: 0
          z: 0.1
        constraint_region:
          primitives:
            - type: 1
              dimensions: [0.02, 0.02, 0.02]
          primitive_poses:
            - position:
                x: 0.2180
                y: -0.5606
                z: 0.2092
              orientation:
                x: 0
                y: 0
                z: 0
                w: 1
          meshes: []
          mesh_poses: []
        weight: 1
    orientation_constraints:
      - header:
          seq: 0
          stamp:
            secs: 0
            nsecs: 0
          frame_id: world
        orientation:
          x: 0.825448
          y: -0.564478
          z: 0
          w: 0
        link_name: panda_hand
        absolute_x_axis_tolerance: 0.05
        absolute_y_axis_tolerance: 0.05
        absolute_z_axis_tolerance: 0.05
        parameterization: 1
        weight: 1
    visibility_constraints: []
path_constraints:
  name: ""
  joint_constraints: []
  position_constraints: []
  orientation_constraints: []
  visibility_constraints: []
trajectory_constraints:
  constraints: []
reference_trajectories: []
pipeline_id: ""
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
cartesian_speed_end_effector_link: ""
max_cartesian_speed: 0
