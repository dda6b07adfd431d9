# table-under problem 0002 of `lesplan generate-problems --scenario table-under --count 4 --seed 1`
# (problem seed 4354685564936845355, scene draw 1).
# Goal region of panda_hand: box [-0.24525, -0.3796, 0.05] .. [0.24525, 0.3796, 0.4089] in the frame at [0.651661706, 0.01342613037, 0] turned 0.0206 rad about z
name: table-under_0002
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.432884, 1.016458, 1.11691, -2.310626, 0.922566, 1.582897, 1.969763]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: [0.651661706, 0.01342613037, 0], orientation: [0, 0, 0.01029981788, 0.9999469555]}
      primitives:
        - {type: box, dimensions: [0.5905, 0.8592, 0.04]}
        - {type: box, dimensions: [0.04, 0.04, 0.4589]}
        - {type: box, dimensions: [0.04, 0.04, 0.4589]}
        - {type: box, dimensions: [0.04, 0.04, 0.4589]}
        - {type: box, dimensions: [0.04, 0.04, 0.4589]}
      primitive_poses:
        - {position: [0, 0, 0.4789], orientation: [0, 0, 0, 1]}
        - {position: [-0.27525, -0.4096, 0.22945], orientation: [0, 0, 0, 1]}
        - {position: [-0.27525, 0.4096, 0.22945], orientation: [0, 0, 0, 1]}
        - {position: [0.27525, -0.4096, 0.22945], orientation: [0, 0, 0, 1]}
        - {position: [0.27525, 0.4096, 0.22945], orientation: [0, 0, 0, 1]}
      operation: 0
