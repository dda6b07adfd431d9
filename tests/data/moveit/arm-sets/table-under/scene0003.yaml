# table-under problem 0003 of `lesplan generate-problems --scenario table-under --count 4 --seed 1`
# (problem seed 15755400384260043838, scene draw 1).
# Goal region of panda_hand: box [-0.2247, -0.4667, 0.05] .. [0.2247, 0.4667, 0.3673] in the frame at [0.5011953292, -0.265981206, 0] turned -0.4879 rad about z
name: table-under_0003
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.475782, -1.1934, 1.077039, -0.212851, 2.285354, 1.359523, 1.258289]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: [0.5011953292, -0.265981206, 0], orientation: [0, 0, -0.2415375471, 0.9703914743]}
      primitives:
        - {type: box, dimensions: [0.5494, 1.0334, 0.04]}
        - {type: box, dimensions: [0.04, 0.04, 0.4173]}
        - {type: box, dimensions: [0.04, 0.04, 0.4173]}
        - {type: box, dimensions: [0.04, 0.04, 0.4173]}
        - {type: box, dimensions: [0.04, 0.04, 0.4173]}
      primitive_poses:
        - {position: [0, 0, 0.4373], orientation: [0, 0, 0, 1]}
        - {position: [-0.2547, -0.4967, 0.20865], orientation: [0, 0, 0, 1]}
        - {position: [-0.2547, 0.4967, 0.20865], orientation: [0, 0, 0, 1]}
        - {position: [0.2547, -0.4967, 0.20865], orientation: [0, 0, 0, 1]}
        - {position: [0.2547, 0.4967, 0.20865], orientation: [0, 0, 0, 1]}
      operation: 0
