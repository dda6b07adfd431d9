# table-pick problem 0003 of `lesplan generate-problems --scenario table-pick --count 4 --seed 1`
# (problem seed 15755400384260043838, scene draw 1).
# Goal region of panda_hand: box [-0.2247, -0.4667, 0.1697] .. [0.2247, 0.4667, 0.3097] in the frame at [0.5011953292, -0.265981206, 0] turned -0.4879 rad about z
name: table-pick_0003
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.952784, 0.359571, 1.079111, -0.980145, -0.780233, 1.717234, -2.535635]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: [0.5011953292, -0.265981206, 0], orientation: [0, 0, -0.2415375471, 0.9703914743]}
      primitives:
        - {type: box, dimensions: [0.5494, 1.0334, 0.04]}
        - {type: box, dimensions: [0.04, 0.04, 0.0697]}
        - {type: box, dimensions: [0.04, 0.04, 0.0697]}
        - {type: box, dimensions: [0.04, 0.04, 0.0697]}
        - {type: box, dimensions: [0.04, 0.04, 0.0697]}
      primitive_poses:
        - {position: [0, 0, 0.0897], orientation: [0, 0, 0, 1]}
        - {position: [-0.2547, -0.4967, 0.03485], orientation: [0, 0, 0, 1]}
        - {position: [-0.2547, 0.4967, 0.03485], orientation: [0, 0, 0, 1]}
        - {position: [0.2547, -0.4967, 0.03485], orientation: [0, 0, 0, 1]}
        - {position: [0.2547, 0.4967, 0.03485], orientation: [0, 0, 0, 1]}
      operation: 0
    - id: clutter
      header: {frame_id: world}
      pose: {position: [0.5011953292, -0.265981206, 0], orientation: [0, 0, -0.2415375471, 0.9703914743]}
      primitives:
        - {type: box, dimensions: [0.0871, 0.0524, 0.0734]}
        - {type: sphere, dimensions: [0.041]}
        - {type: cylinder, dimensions: [0.1922, 0.0206]}
        - {type: sphere, dimensions: [0.0496]}
        - {type: sphere, dimensions: [0.0581]}
        - {type: sphere, dimensions: [0.0377]}
        - {type: sphere, dimensions: [0.031]}
      primitive_poses:
        - {position: [-0.1255, -0.0254, 0.1464], orientation: [0, 0, 0.1188186312, 0.9929159747]}
        - {position: [-0.1521, 0.1735, 0.1507], orientation: [0, 0, 0, 1]}
        - {position: [0.0976, -0.0441, 0.2058], orientation: [0, 0, 0.6640331643, 0.7477031207]}
        - {position: [-0.0583, -0.325, 0.1593], orientation: [0, 0, 0, 1]}
        - {position: [-0.0505, 0.1186, 0.1678], orientation: [0, 0, 0, 1]}
        - {position: [-0.0642, -0.248, 0.1474], orientation: [0, 0, 0, 1]}
        - {position: [-0.0404, 0.0964, 0.1407], orientation: [0, 0, 0, 1]}
      operation: 0
