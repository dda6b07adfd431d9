# Scene 0001 of the fixed-finger problem set (lesplan's tests), in the form MotionBenchMaker
# writes: the robot state names the fingers, which arm.urdf declares fixed.
name: box_0001
robot_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_finger_joint1, panda_finger_joint2]
    position: [1.5, 0.0, 0.035, 0.035]
    velocity: []
    effort: []
  multi_dof_joint_state: {joint_names: [], transforms: [], twist: [], wrench: []}
  attached_collision_objects: []
  is_diff: false
robot_model_name: panda
world:
  collision_objects:
    - id: box
      header: {frame_id: panda_link0}
      primitives:
        - {type: box, dimensions: [0.1, 0.1, 0.1]}
      primitive_poses:
        - position: {x: 0.7, y: 0, z: 0.1}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      operation: 0
is_diff: false
