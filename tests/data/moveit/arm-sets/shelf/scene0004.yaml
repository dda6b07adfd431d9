# shelf problem 0004 of `lesplan generate-problems --scenario shelf --count 4 --seed 1`
# (problem seed 8709371129873690709, scene draw 1).
# Goal region of panda_hand: box [0.05, -0.312, 0.6646] .. [0.29235, 0.312, 0.7939] in the frame at [0.4556245756, 0.1824579023, 0] turned 0.3809 rad about z
name: shelf_0004
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.202107, 0.302623, 2.303878, -0.59146, 2.490455, 0.989034, -2.445772]
world:
  collision_objects:
    - id: shelf
      header: {frame_id: world}
      pose: {position: [0.4556245756, 0.1824579023, 0], orientation: [0, 0, 0.1893007777, 0.9819191492]}
      primitives:
        - {type: box, dimensions: [0.3898, 0.824, 0.02]}
        - {type: box, dimensions: [0.3898, 0.824, 0.02]}
        - {type: box, dimensions: [0.3898, 0.824, 0.02]}
        - {type: box, dimensions: [0.3898, 0.824, 0.02]}
        - {type: box, dimensions: [0.3898, 0.02, 1.2032]}
        - {type: box, dimensions: [0.3898, 0.02, 1.2032]}
        - {type: box, dimensions: [0.02, 0.864, 1.2032]}
      primitive_poses:
        - {position: [0.1949, 0, 0.2653], orientation: [0, 0, 0, 1]}
        - {position: [0.1949, 0, 0.5746], orientation: [0, 0, 0, 1]}
        - {position: [0.1949, 0, 0.8839], orientation: [0, 0, 0, 1]}
        - {position: [0.1949, 0, 1.1932], orientation: [0, 0, 0, 1]}
        - {position: [0.1949, -0.422, 0.6016], orientation: [0, 0, 0, 1]}
        - {position: [0.1949, 0.422, 0.6016], orientation: [0, 0, 0, 1]}
        - {position: [0.3998, 0, 0.6016], orientation: [0, 0, 0, 1]}
      operation: 0
