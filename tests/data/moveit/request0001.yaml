# The motion-plan request of scene0001.yaml, in the form MotionBenchMaker writes (a
# moveit_msgs/MotionPlanRequest dumped as YAML). Authored for lesplan's tests.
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
    joint_constraints:
      - joint_name: panda_joint1
        position: 1.489
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: panda_joint2
        position: 0.342
        tolerance_above: 0.001
        tolerance_below: 0.002
        weight: 1
      - joint_name: panda_joint3
        position: -0.318
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: panda_joint4
        position: -1.702
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: panda_joint5
        position: 0.116
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: panda_joint6
        position: 2.018
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: panda_joint7
        position: 2.134
        tolerance_above: 0.003
        tolerance_below: 0.001
        weight: 1
    position_constraints: []
    orientation_constraints: []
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
