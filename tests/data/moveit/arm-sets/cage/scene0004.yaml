# cage problem 0004 of `lesplan generate-problems --scenario cage --count 4 --seed 1`
# (problem seed 8709371129873690709, scene draw 1).
# Goal region of panda_hand: box [-0.5435, -0.5435, 0.05] .. [0.5435, 0.5435, 1.0844] in the frame at [0, 0, 0] turned 1.4099 rad about z
# Start region of panda_hand: box [-0.5435, -0.5435, 0.05] .. [0.5435, 0.5435, 1.0844] in the frame at [0, 0, 0] turned 1.4099 rad about z
name: cage_0004
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.375391, -0.858423, 2.514951, -2.082967, -2.648191, 1.832893, -0.817405]
world:
  collision_objects:
    - id: cage
      header: {frame_id: world}
      pose: {position: [0, 0, 0], orientation: [0, 0, 0.6479957481, 0.7616439525]}
      primitives:
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [0.0216, 1.2086, 0.0216]}
        - {type: box, dimensions: [0.0216, 1.2086, 0.0216]}
        - {type: box, dimensions: [0.0216, 1.2086, 0.0216]}
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [0.0216, 1.2086, 0.0216]}
        - {type: box, dimensions: [0.0216, 1.2086, 0.0216]}
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [1.2086, 0.0216, 0.0216]}
        - {type: box, dimensions: [1.2086, 0.0216, 0.0216]}
        - {type: box, dimensions: [1.2086, 0.0216, 0.0216]}
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [0.0216, 0.0216, 1.1452]}
        - {type: box, dimensions: [1.2086, 0.0216, 0.0216]}
        - {type: box, dimensions: [1.2086, 0.0216, 0.0216]}
        - {type: box, dimensions: [1.2086, 0.0216, 0.0216]}
        - {type: box, dimensions: [0.0216, 1.2086, 0.0216]}
      primitive_poses:
        - {position: [0.6043, 0.3294, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [0.6043, -0.4104, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [0.6043, -0.6043, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [0.6043, 0, 0.3205], orientation: [0, 0, 0, 1]}
        - {position: [0.6043, 0, 0.2814], orientation: [0, 0, 0, 1]}
        - {position: [0.6043, 0, 1.1452], orientation: [0, 0, 0, 1]}
        - {position: [-0.6043, -0.2844, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [-0.6043, 0.3111, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [-0.6043, 0.6043, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [-0.6043, 0, 0.3682], orientation: [0, 0, 0, 1]}
        - {position: [-0.6043, 0, 1.1452], orientation: [0, 0, 0, 1]}
        - {position: [-0.2603, 0.6043, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [-0.234, 0.6043, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [0.6043, 0.6043, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.6043, 0.776], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.6043, 0.4582], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.6043, 1.1452], orientation: [0, 0, 0, 1]}
        - {position: [0.4018, -0.6043, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [-0.2434, -0.6043, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [-0.6043, -0.6043, 0.5726], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.6043, 0.5891], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.6043, 1.1452], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.0249, 1.1452], orientation: [0, 0, 0, 1]}
        - {position: [-0.0912, 0, 1.1452], orientation: [0, 0, 0, 1]}
      operation: 0
