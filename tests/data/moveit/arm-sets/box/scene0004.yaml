# box problem 0004 of `lesplan generate-problems --scenario box --count 4 --seed 1`
# (problem seed 8709371129873690709, scene draw 1).
# Goal region of panda_hand: box [-0.122, -0.092, 0.03] .. [0.122, 0.092, 0.2314] in the frame at [0.5323503748, 0.002697863027, 0.2035] turned 1.1324 rad about z
name: box_0004
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.633772, 1.087631, -2.679069, -2.394191, 2.735993, 0.89435, -1.344485]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: [0.5609900795, 0.2246522217, 0], orientation: [0, 0, 0.1893007777, 0.9819191492]}
      primitives:
        - {type: box, dimensions: [0.6795, 0.832, 0.04]}
        - {type: box, dimensions: [0.04, 0.04, 0.1635]}
        - {type: box, dimensions: [0.04, 0.04, 0.1635]}
        - {type: box, dimensions: [0.04, 0.04, 0.1635]}
        - {type: box, dimensions: [0.04, 0.04, 0.1635]}
      primitive_poses:
        - {position: [0, 0, 0.1835], orientation: [0, 0, 0, 1]}
        - {position: [-0.31975, -0.396, 0.08175], orientation: [0, 0, 0, 1]}
        - {position: [-0.31975, 0.396, 0.08175], orientation: [0, 0, 0, 1]}
        - {position: [0.31975, -0.396, 0.08175], orientation: [0, 0, 0, 1]}
        - {position: [0.31975, 0.396, 0.08175], orientation: [0, 0, 0, 1]}
      operation: 0
    - id: box
      header: {frame_id: world}
      pose: {position: [0.5323503748, 0.002697863027, 0.2035], orientation: [0, 0, 0.5364289366, 0.8439454935]}
      primitives:
        - {type: box, dimensions: [0.324, 0.264, 0.01]}
        - {type: box, dimensions: [0.324, 0.01, 0.2314]}
        - {type: box, dimensions: [0.01, 0.244, 0.2314]}
        - {type: box, dimensions: [0.324, 0.01, 0.2314]}
        - {type: box, dimensions: [0.01, 0.244, 0.2314]}
      primitive_poses:
        - {position: [0, 0, 0.005], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.127, 0.1157], orientation: [0, 0, 0, 1]}
        - {position: [-0.157, 0, 0.1157], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.127, 0.1157], orientation: [0, 0, 0, 1]}
        - {position: [0.157, 0, 0.1157], orientation: [0, 0, 0, 1]}
      operation: 0
