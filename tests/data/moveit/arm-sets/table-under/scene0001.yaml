# table-under problem 0001 of `lesplan generate-problems --scenario table-under --count 4 --seed 1`
# (problem seed 11400714819323198484, scene draw 1).
# Goal region of panda_hand: box [-0.21655, -0.42095, 0.05] .. [0.21655, 0.42095, 0.3766] in the frame at [0.570098086, -0.1639341707, 0] turned -0.28 rad about z
name: table-under_0001
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.52146, 0.527065, -2.456503, -3.044456, -2.158317, 1.022437, 2.359053]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: [0.570098086, -0.1639341707, 0], orientation: [0, 0, -0.1395431146, 0.9902159962]}
      primitives:
        - {type: box, dimensions: [0.5331, 0.9419, 0.04]}
        - {type: box, dimensions: [0.04, 0.04, 0.4266]}
        - {type: box, dimensions: [0.04, 0.04, 0.4266]}
        - {type: box, dimensions: [0.04, 0.04, 0.4266]}
        - {type: box, dimensions: [0.04, 0.04, 0.4266]}
      primitive_poses:
        - {position: [0, 0, 0.4466], orientation: [0, 0, 0, 1]}
        - {position: [-0.24655, -0.45095, 0.2133], orientation: [0, 0, 0, 1]}
        - {position: [-0.24655, 0.45095, 0.2133], orientation: [0, 0, 0, 1]}
        - {position: [0.24655, -0.45095, 0.2133], orientation: [0, 0, 0, 1]}
        - {position: [0.24655, 0.45095, 0.2133], orientation: [0, 0, 0, 1]}
      operation: 0
