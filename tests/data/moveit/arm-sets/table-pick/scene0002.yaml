# table-pick problem 0002 of `lesplan generate-problems --scenario table-pick --count 4 --seed 1`
# (problem seed 4354685564936845355, scene draw 1).
# Goal region of panda_hand: box [-0.24525, -0.3796, 0.2251] .. [0.24525, 0.3796, 0.3651] in the frame at [0.651661706, 0.01342613037, 0] turned 0.0206 rad about z
name: table-pick_0002
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.170558, 1.202289, -2.513128, -0.510256, -2.169751, 1.209597, -1.242247]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: [0.651661706, 0.01342613037, 0], orientation: [0, 0, 0.01029981788, 0.9999469555]}
      primitives:
        - {type: box, dimensions: [0.5905, 0.8592, 0.04]}
        - {type: box, dimensions: [0.04, 0.04, 0.1251]}
        - {type: box, dimensions: [0.04, 0.04, 0.1251]}
        - {type: box, dimensions: [0.04, 0.04, 0.1251]}
        - {type: box, dimensions: [0.04, 0.04, 0.1251]}
      primitive_poses:
        - {position: [0, 0, 0.1451], orientation: [0, 0, 0, 1]}
        - {position: [-0.27525, -0.4096, 0.06255], orientation: [0, 0, 0, 1]}
        - {position: [-0.27525, 0.4096, 0.06255], orientation: [0, 0, 0, 1]}
        - {position: [0.27525, -0.4096, 0.06255], orientation: [0, 0, 0, 1]}
        - {position: [0.27525, 0.4096, 0.06255], orientation: [0, 0, 0, 1]}
      operation: 0
    - id: clutter
      header: {frame_id: world}
      pose: {position: [0.651661706, 0.01342613037, 0], orientation: [0, 0, 0.01029981788, 0.9999469555]}
      primitives:
        - {type: cylinder, dimensions: [0.1776, 0.0327]}
        - {type: box, dimensions: [0.1025, 0.1005, 0.0561]}
        - {type: cylinder, dimensions: [0.1485, 0.0322]}
        - {type: cylinder, dimensions: [0.1379, 0.0361]}
        - {type: cylinder, dimensions: [0.0902, 0.0485]}
      primitive_poses:
        - {position: [0.1414, 0.1463, 0.2539], orientation: [0, 0, 0.3878519767, 0.9217216739]}
        - {position: [0.1197, -0.2252, 0.19315], orientation: [0, 0, 0.8725265341, 0.4885667275]}
        - {position: [0.0213, 0.2786, 0.23935], orientation: [0, 0, 0.662910863, 0.7486983289]}
        - {position: [0.2288, -0.2038, 0.23405], orientation: [0, 0, 0.2539384323, 0.9672203847]}
        - {position: [0.0166, 0.0779, 0.2102], orientation: [0, 0, 0.9776338483, 0.2103141901]}
      operation: 0
