# cage problem 0003 of `lesplan generate-problems --scenario cage --count 4 --seed 1`
# (problem seed 15755400384260043838, scene draw 1).
# Goal region of panda_hand: box [-0.50155, -0.50155, 0.05] .. [0.50155, 0.50155, 0.86215] in the frame at [0, 0, 0] turned 0.3882 rad about z
# Start region of panda_hand: box [-0.50155, -0.50155, 0.05] .. [0.50155, 0.50155, 0.86215] in the frame at [0, 0, 0] turned 0.3882 rad about z
name: cage_0003
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.427531, 0.895983, 0.372238, -1.78529, -1.392784, 1.192081, 1.973316]
world:
  collision_objects:
    - id: cage
      header: {frame_id: world}
      pose: {position: [0, 0, 0], orientation: [0, 0, 0.1928835137, 0.9812216621]}
      primitives:
        - {type: box, dimensions: [0.0317, 0.0317, 0.928]}
        - {type: box, dimensions: [0.0317, 0.0317, 0.928]}
        - {type: box, dimensions: [0.0317, 1.1348, 0.0317]}
        - {type: box, dimensions: [0.0317, 1.1348, 0.0317]}
        - {type: box, dimensions: [0.0317, 0.0317, 0.928]}
        - {type: box, dimensions: [0.0317, 0.0317, 0.928]}
        - {type: box, dimensions: [0.0317, 1.1348, 0.0317]}
        - {type: box, dimensions: [0.0317, 1.1348, 0.0317]}
        - {type: box, dimensions: [0.0317, 1.1348, 0.0317]}
        - {type: box, dimensions: [0.0317, 0.0317, 0.928]}
        - {type: box, dimensions: [0.0317, 0.0317, 0.928]}
        - {type: box, dimensions: [1.1348, 0.0317, 0.0317]}
        - {type: box, dimensions: [1.1348, 0.0317, 0.0317]}
        - {type: box, dimensions: [1.1348, 0.0317, 0.0317]}
        - {type: box, dimensions: [0.0317, 0.0317, 0.928]}
        - {type: box, dimensions: [0.0317, 0.0317, 0.928]}
        - {type: box, dimensions: [0.0317, 0.0317, 0.928]}
        - {type: box, dimensions: [1.1348, 0.0317, 0.0317]}
        - {type: box, dimensions: [1.1348, 0.0317, 0.0317]}
        - {type: box, dimensions: [1.1348, 0.0317, 0.0317]}
        - {type: box, dimensions: [1.1348, 0.0317, 0.0317]}
        - {type: box, dimensions: [0.0317, 1.1348, 0.0317]}
        - {type: box, dimensions: [0.0317, 1.1348, 0.0317]}
      primitive_poses:
        - {position: [0.5674, 0.0962, 0.464], orientation: [0, 0, 0, 1]}
        - {position: [0.5674, -0.5674, 0.464], orientation: [0, 0, 0, 1]}
        - {position: [0.5674, 0, 0.4496], orientation: [0, 0, 0, 1]}
        - {position: [0.5674, 0, 0.928], orientation: [0, 0, 0, 1]}
        - {position: [-0.5674, -0.3206, 0.464], orientation: [0, 0, 0, 1]}
        - {position: [-0.5674, 0.5674, 0.464], orientation: [0, 0, 0, 1]}
        - {position: [-0.5674, 0, 0.2816], orientation: [0, 0, 0, 1]}
        - {position: [-0.5674, 0, 0.4206], orientation: [0, 0, 0, 1]}
        - {position: [-0.5674, 0, 0.928], orientation: [0, 0, 0, 1]}
        - {position: [0.1738, 0.5674, 0.464], orientation: [0, 0, 0, 1]}
        - {position: [0.5674, 0.5674, 0.464], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.5674, 0.6722], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.5674, 0.3929], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.5674, 0.928], orientation: [0, 0, 0, 1]}
        - {position: [-0.0441, -0.5674, 0.464], orientation: [0, 0, 0, 1]}
        - {position: [-0.0352, -0.5674, 0.464], orientation: [0, 0, 0, 1]}
        - {position: [-0.5674, -0.5674, 0.464], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.5674, 0.2104], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.5674, 0.928], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.1213, 0.928], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.3255, 0.928], orientation: [0, 0, 0, 1]}
        - {position: [0.2769, 0, 0.928], orientation: [0, 0, 0, 1]}
        - {position: [0.1421, 0, 0.928], orientation: [0, 0, 0, 1]}
      operation: 0
