# table-under problem 0004 of `lesplan generate-problems --scenario table-under --count 4 --seed 1`
# (problem seed 8709371129873690709, scene draw 1).
# Goal region of panda_hand: box [-0.28975, -0.366, 0.05] .. [0.28975, 0.366, 0.4377] in the frame at [0.5609900795, 0.2246522217, 0] turned 0.3809 rad about z
name: table-under_0004
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.787606, -1.630022, -1.589347, -0.153368, -1.49576, 0.99277, 0.364849]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: [0.5609900795, 0.2246522217, 0], orientation: [0, 0, 0.1893007777, 0.9819191492]}
      primitives:
        - {type: box, dimensions: [0.6795, 0.832, 0.04]}
        - {type: box, dimensions: [0.04, 0.04, 0.4877]}
        - {type: box, dimensions: [0.04, 0.04, 0.4877]}
        - {type: box, dimensions: [0.04, 0.04, 0.4877]}
        - {type: box, dimensions: [0.04, 0.04, 0.4877]}
      primitive_poses:
        - {position: [0, 0, 0.5077], orientation: [0, 0, 0, 1]}
        - {position: [-0.31975, -0.396, 0.24385], orientation: [0, 0, 0, 1]}
        - {position: [-0.31975, 0.396, 0.24385], orientation: [0, 0, 0, 1]}
        - {position: [0.31975, -0.396, 0.24385], orientation: [0, 0, 0, 1]}
        - {position: [0.31975, 0.396, 0.24385], orientation: [0, 0, 0, 1]}
      operation: 0
