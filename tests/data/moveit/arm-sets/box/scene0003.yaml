# box problem 0003 of `lesplan generate-problems --scenario box --count 4 --seed 1`
# (problem seed 15755400384260043838, scene draw 1).
# Goal region of panda_hand: box [-0.1052, -0.10155, 0.03] .. [0.1052, 0.10155, 0.1973] in the frame at [0.3632085257, -0.3869065221, 0.1097] turned -0.3468 rad about z
name: box_0003
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.017852, 0.880269, 1.71652, -1.114349, -0.650929, 2.34659, -2.302777]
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
    - id: box
      header: {frame_id: world}
      pose: {position: [0.3632085257, -0.3869065221, 0.1097], orientation: [0, 0, -0.1725323529, 0.9850038514]}
      primitives:
        - {type: box, dimensions: [0.2904, 0.2831, 0.01]}
        - {type: box, dimensions: [0.2904, 0.01, 0.1973]}
        - {type: box, dimensions: [0.01, 0.2631, 0.1973]}
        - {type: box, dimensions: [0.2904, 0.01, 0.1973]}
        - {type: box, dimensions: [0.01, 0.2631, 0.1973]}
      primitive_poses:
        - {position: [0, 0, 0.005], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.13655, 0.09865], orientation: [0, 0, 0, 1]}
        - {position: [-0.1402, 0, 0.09865], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.13655, 0.09865], orientation: [0, 0, 0, 1]}
        - {position: [0.1402, 0, 0.09865], orientation: [0, 0, 0, 1]}
      operation: 0
