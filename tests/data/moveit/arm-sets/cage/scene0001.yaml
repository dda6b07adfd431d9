# cage problem 0001 of `lesplan generate-problems --scenario cage --count 4 --seed 1`
# (problem seed 11400714819323198484, scene draw 2).
# Goal region of panda_hand: box [-0.59695, -0.59695, 0.05] .. [0.59695, 0.59695, 1.03905] in the frame at [0, 0, 0] turned 0.8994 rad about z
# Start region of panda_hand: box [-0.59695, -0.59695, 0.05] .. [0.59695, 0.59695, 1.03905] in the frame at [0, 0, 0] turned 0.8994 rad about z
name: cage_0001
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.586796, 1.426062, -1.983424, -2.080824, -1.690555, 1.696162, 1.372252]
world:
  collision_objects:
    - id: cage
      header: {frame_id: world}
      pose: {position: [0, 0, 0], orientation: [0, 0, 0.4346953804, 0.9005775515]}
      primitives:
        - {type: box, dimensions: [0.0357, 0.0357, 1.1069]}
        - {type: box, dimensions: [0.0357, 0.0357, 1.1069]}
        - {type: box, dimensions: [0.0357, 1.3296, 0.0357]}
        - {type: box, dimensions: [0.0357, 1.3296, 0.0357]}
        - {type: box, dimensions: [0.0357, 1.3296, 0.0357]}
        - {type: box, dimensions: [0.0357, 0.0357, 1.1069]}
        - {type: box, dimensions: [0.0357, 0.0357, 1.1069]}
        - {type: box, dimensions: [0.0357, 0.0357, 1.1069]}
        - {type: box, dimensions: [0.0357, 1.3296, 0.0357]}
        - {type: box, dimensions: [0.0357, 1.3296, 0.0357]}
        - {type: box, dimensions: [0.0357, 0.0357, 1.1069]}
        - {type: box, dimensions: [0.0357, 0.0357, 1.1069]}
        - {type: box, dimensions: [0.0357, 0.0357, 1.1069]}
        - {type: box, dimensions: [1.3296, 0.0357, 0.0357]}
        - {type: box, dimensions: [1.3296, 0.0357, 0.0357]}
        - {type: box, dimensions: [1.3296, 0.0357, 0.0357]}
        - {type: box, dimensions: [0.0357, 0.0357, 1.1069]}
        - {type: box, dimensions: [0.0357, 0.0357, 1.1069]}
        - {type: box, dimensions: [0.0357, 0.0357, 1.1069]}
        - {type: box, dimensions: [1.3296, 0.0357, 0.0357]}
        - {type: box, dimensions: [1.3296, 0.0357, 0.0357]}
        - {type: box, dimensions: [1.3296, 0.0357, 0.0357]}
        - {type: box, dimensions: [1.3296, 0.0357, 0.0357]}
        - {type: box, dimensions: [0.0357, 1.3296, 0.0357]}
        - {type: box, dimensions: [0.0357, 1.3296, 0.0357]}
      primitive_poses:
        - {position: [0.6648, 0.1934, 0.55345], orientation: [0, 0, 0, 1]}
        - {position: [0.6648, -0.6648, 0.55345], orientation: [0, 0, 0, 1]}
        - {position: [0.6648, 0, 0.637], orientation: [0, 0, 0, 1]}
        - {position: [0.6648, 0, 0.2207], orientation: [0, 0, 0, 1]}
        - {position: [0.6648, 0, 1.1069], orientation: [0, 0, 0, 1]}
        - {position: [-0.6648, -0.391, 0.55345], orientation: [0, 0, 0, 1]}
        - {position: [-0.6648, -0.4934, 0.55345], orientation: [0, 0, 0, 1]}
        - {position: [-0.6648, 0.6648, 0.55345], orientation: [0, 0, 0, 1]}
        - {position: [-0.6648, 0, 0.8759], orientation: [0, 0, 0, 1]}
        - {position: [-0.6648, 0, 1.1069], orientation: [0, 0, 0, 1]}
        - {position: [0.4571, 0.6648, 0.55345], orientation: [0, 0, 0, 1]}
        - {position: [-0.3586, 0.6648, 0.55345], orientation: [0, 0, 0, 1]}
        - {position: [0.6648, 0.6648, 0.55345], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.6648, 0.9006], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.6648, 0.4246], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.6648, 1.1069], orientation: [0, 0, 0, 1]}
        - {position: [0.3019, -0.6648, 0.55345], orientation: [0, 0, 0, 1]}
        - {position: [0.0526, -0.6648, 0.55345], orientation: [0, 0, 0, 1]}
        - {position: [-0.6648, -0.6648, 0.55345], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.6648, 0.8723], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.6648, 1.1069], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.0239, 1.1069], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.3019, 1.1069], orientation: [0, 0, 0, 1]}
        - {position: [-0.0689, 0, 1.1069], orientation: [0, 0, 0, 1]}
        - {position: [-0.0569, 0, 1.1069], orientation: [0, 0, 0, 1]}
      operation: 0
