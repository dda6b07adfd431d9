# shelf problem 0003 of `lesplan generate-problems --scenario shelf --count 4 --seed 1`
# (problem seed 15755400384260043838, scene draw 1).
# Goal region of panda_hand: box [0.05, -0.38755, 0.3106] .. [0.243525, 0.38755, 0.4527] in the frame at [0.408976802, -0.2170414141, 0] turned -0.4879 rad about z
name: shelf_0003
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.621177, 1.390474, -0.780775, -0.91892, -0.273516, 1.725429, -0.658753]
world:
  collision_objects:
    - id: shelf
      header: {frame_id: world}
      pose: {position: [0.408976802, -0.2170414141, 0], orientation: [0, 0, -0.2415375471, 0.9703914743]}
      primitives:
        - {type: box, dimensions: [0.3247, 0.9751, 0.02]}
        - {type: box, dimensions: [0.3247, 0.9751, 0.02]}
        - {type: box, dimensions: [0.3247, 0.9751, 0.02]}
        - {type: box, dimensions: [0.3247, 0.02, 0.8748]}
        - {type: box, dimensions: [0.3247, 0.02, 0.8748]}
        - {type: box, dimensions: [0.02, 1.0151, 0.8748]}
      primitive_poses:
        - {position: [0.16235, 0, 0.2206], orientation: [0, 0, 0, 1]}
        - {position: [0.16235, 0, 0.5427], orientation: [0, 0, 0, 1]}
        - {position: [0.16235, 0, 0.8648], orientation: [0, 0, 0, 1]}
        - {position: [0.16235, -0.49755, 0.4374], orientation: [0, 0, 0, 1]}
        - {position: [0.16235, 0.49755, 0.4374], orientation: [0, 0, 0, 1]}
        - {position: [0.3347, 0, 0.4374], orientation: [0, 0, 0, 1]}
      operation: 0
