# cage problem 0001 of `lesplan generate-problems --scenario cage --count 4 --seed 1`
# (problem seed 11400714819323198484, scene draw 1).
# Goal region of panda_hand: box [-0.52965, -0.52965, 0.05] .. [0.52965, 0.52965, 0.91645] in the frame at [0, 0, 0] turned 0.2596 rad about z
# Start region of panda_hand: box [-0.52965, -0.52965, 0.05] .. [0.52965, 0.52965, 0.91645] in the frame at [0, 0, 0] turned 0.2596 rad about z
name: cage_0001
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.065593, 0.150715, -2.466533, -2.581067, -0.685878, 0.770736, 2.123476]
world:
  collision_objects:
    - id: cage
      header: {frame_id: world}
      pose: {position: [0, 0, 0], orientation: [0, 0, 0.1294358276, 0.9915878007]}
      primitives:
        - {type: box, dimensions: [0.0271, 0.0271, 0.98]}
        - {type: box, dimensions: [0.0271, 0.0271, 0.98]}
        - {type: box, dimensions: [0.0271, 1.1864, 0.0271]}
        - {type: box, dimensions: [0.0271, 1.1864, 0.0271]}
        - {type: box, dimensions: [0.0271, 0.0271, 0.98]}
        - {type: box, dimensions: [0.0271, 0.0271, 0.98]}
        - {type: box, dimensions: [0.0271, 0.0271, 0.98]}
        - {type: box, dimensions: [0.0271, 1.1864, 0.0271]}
        - {type: box, dimensions: [0.0271, 1.1864, 0.0271]}
        - {type: box, dimensions: [0.0271, 0.0271, 0.98]}
        - {type: box, dimensions: [0.0271, 0.0271, 0.98]}
        - {type: box, dimensions: [0.0271, 0.0271, 0.98]}
        - {type: box, dimensions: [1.1864, 0.0271, 0.0271]}
        - {type: box, dimensions: [1.1864, 0.0271, 0.0271]}
        - {type: box, dimensions: [1.1864, 0.0271, 0.0271]}
        - {type: box, dimensions: [0.0271, 0.0271, 0.98]}
        - {type: box, dimensions: [0.0271, 0.0271, 0.98]}
        - {type: box, dimensions: [0.0271, 0.0271, 0.98]}
        - {type: box, dimensions: [1.1864, 0.0271, 0.0271]}
        - {type: box, dimensions: [1.1864, 0.0271, 0.0271]}
        - {type: box, dimensions: [1.1864, 0.0271, 0.0271]}
        - {type: box, dimensions: [0.0271, 1.1864, 0.0271]}
        - {type: box, dimensions: [0.0271, 1.1864, 0.0271]}
      primitive_poses:
        - {position: [0.5932, -0.346, 0.49], orientation: [0, 0, 0, 1]}
        - {position: [0.5932, -0.5932, 0.49], orientation: [0, 0, 0, 1]}
        - {position: [0.5932, 0, 0.7662], orientation: [0, 0, 0, 1]}
        - {position: [0.5932, 0, 0.98], orientation: [0, 0, 0, 1]}
        - {position: [-0.5932, 0.3402, 0.49], orientation: [0, 0, 0, 1]}
        - {position: [-0.5932, 0.363, 0.49], orientation: [0, 0, 0, 1]}
        - {position: [-0.5932, 0.5932, 0.49], orientation: [0, 0, 0, 1]}
        - {position: [-0.5932, 0, 0.6285], orientation: [0, 0, 0, 1]}
        - {position: [-0.5932, 0, 0.98], orientation: [0, 0, 0, 1]}
        - {position: [-0.2431, 0.5932, 0.49], orientation: [0, 0, 0, 1]}
        - {position: [-0.3739, 0.5932, 0.49], orientation: [0, 0, 0, 1]}
        - {position: [0.5932, 0.5932, 0.49], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.5932, 0.6813], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.5932, 0.2267], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.5932, 0.98], orientation: [0, 0, 0, 1]}
        - {position: [-0.1852, -0.5932, 0.49], orientation: [0, 0, 0, 1]}
        - {position: [-0.4, -0.5932, 0.49], orientation: [0, 0, 0, 1]}
        - {position: [-0.5932, -0.5932, 0.49], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.5932, 0.2701], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.5932, 0.98], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.2335, 0.98], orientation: [0, 0, 0, 1]}
        - {position: [0.1475, 0, 0.98], orientation: [0, 0, 0, 1]}
        - {position: [-0.4182, 0, 0.98], orientation: [0, 0, 0, 1]}
      operation: 0
