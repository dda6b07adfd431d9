# box problem 0002 of `lesplan generate-problems --scenario box --count 4 --seed 1`
# (problem seed 4354685564936845355, scene draw 3).
# Goal region of panda_hand: box [-0.0627, -0.1525, 0.03] .. [0.0627, 0.1525, 0.2497] in the frame at [0.6409837249, 0.1028213715, 0.1237] turned -0.3368 rad about z
name: box_0002
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.732172, 0.956585, 0.94577, -1.053315, -2.86953, 2.197157, 1.65233]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: [0.603351074, 0.1328319295, 0], orientation: [0, 0, 0.1081381246, 0.994135879]}
      primitives:
        - {type: box, dimensions: [0.6573, 1.153, 0.04]}
        - {type: box, dimensions: [0.04, 0.04, 0.0837]}
        - {type: box, dimensions: [0.04, 0.04, 0.0837]}
        - {type: box, dimensions: [0.04, 0.04, 0.0837]}
        - {type: box, dimensions: [0.04, 0.04, 0.0837]}
      primitive_poses:
        - {position: [0, 0, 0.1037], orientation: [0, 0, 0, 1]}
        - {position: [-0.30865, -0.5565, 0.04185], orientation: [0, 0, 0, 1]}
        - {position: [-0.30865, 0.5565, 0.04185], orientation: [0, 0, 0, 1]}
        - {position: [0.30865, -0.5565, 0.04185], orientation: [0, 0, 0, 1]}
        - {position: [0.30865, 0.5565, 0.04185], orientation: [0, 0, 0, 1]}
      operation: 0
    - id: box
      header: {frame_id: world}
      pose: {position: [0.6409837249, 0.1028213715, 0.1237], orientation: [0, 0, -0.1676051976, 0.985854197]}
      primitives:
        - {type: box, dimensions: [0.2054, 0.385, 0.01]}
        - {type: box, dimensions: [0.2054, 0.01, 0.2497]}
        - {type: box, dimensions: [0.01, 0.365, 0.2497]}
        - {type: box, dimensions: [0.2054, 0.01, 0.2497]}
        - {type: box, dimensions: [0.01, 0.365, 0.2497]}
      primitive_poses:
        - {position: [0, 0, 0.005], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.1875, 0.12485], orientation: [0, 0, 0, 1]}
        - {position: [-0.0977, 0, 0.12485], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.1875, 0.12485], orientation: [0, 0, 0, 1]}
        - {position: [0.0977, 0, 0.12485], orientation: [0, 0, 0, 1]}
      operation: 0
